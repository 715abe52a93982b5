"""``python -m rlcore algo=nfqca env=cartpole``: the same as ``rlcore-train`` and ``python train.py``."""

from rlcore.cli import main

main()
