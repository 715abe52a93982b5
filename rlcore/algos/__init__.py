"""The algorithms, one per file; ``ALGORITHMS`` maps each ``algo.name`` to (class, config)."""

from rlcore.algos.nfq import NFQ, NFQConfig
from rlcore.algos.nfqca import NFQCA, NFQCAConfig

ALGORITHMS = {
    "nfq": (NFQ, NFQConfig),
    "nfqca": (NFQCA, NFQCAConfig),
}
