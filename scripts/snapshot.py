"""Render one frame of an rlcore environment to a PNG (for docs and quick looks).

python scripts/snapshot.py --env rlcore/CartPole-v0 --qpos 0.5 0.3 --out docs/cartpole.png
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import gymnasium as gym  # noqa: E402
import mujoco  # noqa: E402
from PIL import Image  # noqa: E402

import rlcore.envs  # noqa: E402, F401


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="rlcore/CartPole-v0", choices=rlcore.envs.MUJOCO_ENV_IDS)
    parser.add_argument("--qpos", type=float, nargs="*", help="joint positions to show (default: a reset state)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()

    env = gym.make(args.env, render_mode="rgb_array")
    env.reset(seed=args.seed)
    raw = env.unwrapped
    if args.qpos:
        if len(args.qpos) != raw.model.nq:
            parser.error(f"--qpos takes {raw.model.nq} values for {args.env}, got {len(args.qpos)}")
        raw.data.qpos[:] = args.qpos
        mujoco.mj_forward(raw.model, raw.data)
    try:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        Image.fromarray(env.render()).save(args.out)
    except OSError as error:
        parser.error(f"--out {args.out} cannot be written ({error.strerror})")
    env.close()
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
