"""The algorithms, one per file; ``ALGORITHMS`` maps each ``algo.name`` to (class, config)."""

from rlcore.algos.actor_critic import ActorCritic, ActorCriticConfig
from rlcore.algos.cmaes import CMAES, CMAESConfig
from rlcore.algos.enac import ENAC, ENACConfig
from rlcore.algos.fd import FD, FDConfig
from rlcore.algos.hierarchical import Hierarchical, HierarchicalConfig
from rlcore.algos.lspi import LSPI, LSPIConfig
from rlcore.algos.mc import MonteCarlo, MonteCarloConfig
from rlcore.algos.nfq import NFQ, NFQConfig
from rlcore.algos.nfqca import NFQCA, NFQCAConfig
from rlcore.algos.npg import NPG, NPGConfig
from rlcore.algos.pgpe import PGPE, PGPEConfig
from rlcore.algos.policy_iteration import PolicyIteration, PolicyIterationConfig
from rlcore.algos.power import PoWER, PoWERConfig
from rlcore.algos.qlearning import QLearning, QLearningConfig
from rlcore.algos.reinforce import Reinforce, ReinforceConfig
from rlcore.algos.sarsa import Sarsa, SarsaConfig
from rlcore.algos.value_iteration import ValueIteration, ValueIterationConfig

ALGORITHMS = {
    "nfq": (NFQ, NFQConfig),
    "nfqca": (NFQCA, NFQCAConfig),
    "value_iteration": (ValueIteration, ValueIterationConfig),
    "policy_iteration": (PolicyIteration, PolicyIterationConfig),
    "mc": (MonteCarlo, MonteCarloConfig),
    "sarsa": (Sarsa, SarsaConfig),
    "qlearning": (QLearning, QLearningConfig),
    "lspi": (LSPI, LSPIConfig),
    "actor_critic": (ActorCritic, ActorCriticConfig),
    "fd": (FD, FDConfig),
    "pgpe": (PGPE, PGPEConfig),
    "cmaes": (CMAES, CMAESConfig),
    "reinforce": (Reinforce, ReinforceConfig),
    "enac": (ENAC, ENACConfig),
    "npg": (NPG, NPGConfig),
    "hierarchical": (Hierarchical, HierarchicalConfig),
    "power": (PoWER, PoWERConfig),
}
