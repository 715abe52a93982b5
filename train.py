"""Train an agent: ``python train.py algo=nfqca env=cartpole seed=3`` (``--help`` lists the options).

The same as ``rlcore-train ...`` and ``python -m rlcore ...`` (rlcore/cli.py).
"""

from rlcore.cli import main

if __name__ == "__main__":
    main()
