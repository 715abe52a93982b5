"""Evaluate a run's greedy policy from its checkpoint: success, return, and a video of one episode.

    python scripts/evaluate.py run_dir=runs/power-ball_in_cup-catch/seed0-... [episodes=5] [video=true] \
        [video_episode=1]
    python scripts/evaluate.py --run-dir runs/... [--episodes 5] [--no-video] [--video-episode 1]

The run is rebuilt from its ``.hydra/config.yaml`` (as ``train.py`` built it) and its learner
from ``checkpoint.pt`` (``rlcore.api.load_run``); the greedy policy (an episodic learner's mean
parameters, a step-based learner's ``act(obs, explore=False)``: ``GreedyPolicy``) runs from the
same fixed start states as the trainer's evaluations, through the trainer's episode loop.
Results go to ``<run_dir>/evaluation/``:

* ``evaluation.json``: success rate, mean return, every episode's return, length and success
* ``episode.gif``: one episode, the first unless ``video_episode`` names another, rendered
  offscreen (MuJoCo environments only; pillow writes the GIF, so no video codec is needed);
  skipped with the reason printed when no OpenGL backend is available
* ``frames.png``: eight frames of that episode side by side
* TensorBoard events: ``evaluate/*`` scalars, the strip of frames as an image
  (``evaluate/frames``) and the video's path as text (TensorBoard's ``add_video`` needs moviepy,
  which the project does not install)
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402
from PIL import Image  # noqa: E402
from torch.utils.tensorboard import SummaryWriter  # noqa: E402

import rlcore.envs  # noqa: E402
from rlcore.algos.base import GreedyPolicy  # noqa: E402
from rlcore.api import load_run  # noqa: E402
from rlcore.episode import run_episode  # noqa: E402
from rlcore.errors import BadInput  # noqa: E402
from rlcore.trainer import EVAL_SEED_OFFSET  # noqa: E402

VIDEO_FPS = 25  # frames per second of the GIF (every k-th control step, played in real time)
VIDEO_WIDTH, VIDEO_HEIGHT = 320, 240
STRIP_FRAMES = 8  # frames of the video in the TensorBoard image


def make_env(experiment, video: bool) -> tuple[gym.Env, str | None]:
    """The evaluation env, rendering offscreen when asked and possible; else (env, why not)."""
    kwargs = experiment.env.make_kwargs()
    if not video:
        return gym.make(experiment.env.id, **kwargs), "not asked for"
    if experiment.env.id not in rlcore.envs.MUJOCO_ENV_IDS:
        return gym.make(experiment.env.id, **kwargs), f"{experiment.env.id} does not render frames"
    env = gym.make(experiment.env.id, **kwargs, render_mode="rgb_array", width=VIDEO_WIDTH, height=VIDEO_HEIGHT)
    try:
        env.reset(seed=0)
        env.render()
    except Exception as error:  # no usable OpenGL backend (EGL / OSMesa): evaluate without a video
        env.close()
        return gym.make(experiment.env.id, **kwargs), f"offscreen rendering is not available: {error}"
    return env, None


def evaluate(run_dir: Path, episodes: int, video: bool, video_episode: int = 1) -> dict:
    """Run ``episodes`` greedy episodes from the trainer's evaluation starts; render the
    ``video_episode``-th (1-based) when ``video``."""
    experiment, learner = load_run(run_dir)
    torch.set_num_threads(experiment.trainer.torch_threads)
    policy = GreedyPolicy(learner)
    env, no_video_reason = make_env(experiment, video)
    frame_every = 0
    if no_video_reason is None:
        frame_every = max(1, round(env.metadata["render_fps"] / VIDEO_FPS))
    results, frames = [], []
    for k in range(episodes):
        seed = experiment.seed + EVAL_SEED_OFFSET + k  # the trainer's evaluation start states
        policy.reset()
        episode = run_episode(env, policy, seed, frame_every=frame_every if k == video_episode - 1 else 0)
        results.append(
            {"seed": seed, "return": episode.episode_return, "length": episode.length, "success": episode.success}
        )
        frames = frames or episode.frames
    env.close()

    out = run_dir / "evaluation"
    out.mkdir(exist_ok=True)
    video_path, strip = None, None
    if frames:
        video_path = out / "episode.gif"
        images = [Image.fromarray(frame) for frame in frames]
        images[0].save(video_path, save_all=True, append_images=images[1:], duration=1000 // VIDEO_FPS, loop=0)
        strip = frame_strip(frames)
        Image.fromarray(strip).save(out / "frames.png")
    summary = {
        "run_dir": str(run_dir),
        "algo": experiment.algo.name,
        "env": experiment.env.name,
        "episodes": episodes,
        "success_rate": float(np.mean([r["success"] for r in results])),
        "mean_return": float(np.mean([r["return"] for r in results])),
        "video": str(video_path) if video_path else None,
        "video_episode": video_episode if video_path else None,
        "no_video_reason": no_video_reason,
        "results": results,
    }
    (out / "evaluation.json").write_text(json.dumps(summary, indent=2) + "\n")
    log_to_tensorboard(out, summary, strip)
    return summary


def frame_strip(frames: list) -> np.ndarray:
    """``STRIP_FRAMES`` frames spread evenly over the episode, side by side."""
    picks = np.linspace(0, len(frames) - 1, min(STRIP_FRAMES, len(frames))).round().astype(int)
    return np.concatenate([frames[i] for i in picks], axis=1)


def log_to_tensorboard(out: Path, summary: dict, strip: np.ndarray | None) -> None:
    writer = SummaryWriter(log_dir=str(out))
    writer.add_scalar("evaluate/success_rate", summary["success_rate"], 0)
    writer.add_scalar("evaluate/mean_return", summary["mean_return"], 0)
    if strip is not None:
        writer.add_image("evaluate/frames", strip, 0, dataformats="HWC")
        writer.add_text("evaluate/video", summary["video"], 0)
    writer.close()


def parse_args(argv: list[str]) -> argparse.Namespace:
    """``--run-dir X`` or ``run_dir=X`` (Hydra style), likewise for the other options."""
    argv = [
        f"--{arg.split('=', 1)[0].replace('_', '-')}={arg.split('=', 1)[1]}"
        if "=" in arg and not arg.startswith("-")
        else arg
        for arg in argv
    ]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run-dir", type=Path, required=True, help="a run directory with checkpoint.pt")
    parser.add_argument("--episodes", type=int, default=5, help="greedy episodes (default 5)")
    parser.add_argument("--video", default="true", choices=["true", "false"], help="render one episode")
    parser.add_argument("--video-episode", type=int, default=1, help="which episode to render (default 1, the first)")
    parser.add_argument("--no-video", dest="video", action="store_const", const="false")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.exit(2, f"error: episodes={args.episodes} is not allowed; episodes >= 1\n")
    if not 1 <= args.video_episode <= args.episodes:
        parser.exit(
            2,
            f"error: video_episode={args.video_episode} is not allowed; "
            f"1 <= video_episode <= episodes ({args.episodes})\n",
        )
    return args


def main() -> None:
    args = parse_args(sys.argv[1:])
    try:
        summary = evaluate(args.run_dir, args.episodes, args.video == "true", args.video_episode)
    except BadInput as error:
        print(f"error: {error}", file=sys.stderr)
        sys.exit(2)
    successes = round(summary["success_rate"] * summary["episodes"])
    print(
        f"greedy policy of {summary['algo']} on {summary['env']}: {successes}/{summary['episodes']} episodes "
        f"successful, mean return {summary['mean_return']:.3f}"
    )
    print(
        f"video of episode {summary['video_episode']}: {summary['video']}"
        if summary["video"]
        else f"no video: {summary['no_video_reason']}"
    )
    print(f"results: {args.run_dir / 'evaluation' / 'evaluation.json'}")


if __name__ == "__main__":
    main()
