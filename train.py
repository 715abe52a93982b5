"""Train an agent: ``python train.py algo=nfqca env=cartpole seed=3`` (``--help`` lists the options).

The same as ``rlcore-train ...`` and ``python -m rlcore ...`` (rlcore/cli.py). The import sits under
``__main__``: a rollout worker process imports this file again, and needs none of it.
"""

if __name__ == "__main__":
    from rlcore.cli import main

    main()
