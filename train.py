"""Train an agent: ``python train.py algo=nfqca env=cartpole seed=3`` (see configs/train.yaml)."""

import sys
from pathlib import Path

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from rlcore.cli import preflight, run_job
from rlcore.run import run


@hydra.main(version_base="1.3", config_path="configs", config_name="train")
def main(cfg: DictConfig) -> float:
    run_dir = Path(HydraConfig.get().runtime.output_dir)
    objective = run_job(run, cfg, run_dir)
    print(f"run directory: {run_dir}\nsee the curves with: tensorboard --logdir {run_dir}")
    return objective


if __name__ == "__main__":
    preflight(sys.argv[1:])
    main()
