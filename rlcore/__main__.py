"""``python -m rlcore algo=nfqca env=cartpole``: the same as ``rlcore-train`` and ``python train.py``.

``main`` imports the command line on first call: the console script ``rlcore-train`` imports this
module, and so does each rollout worker process it spawns, which needs none of the command line.
"""


def main() -> None:
    from rlcore.cli import main as train_main

    train_main()


if __name__ == "__main__":
    main()
