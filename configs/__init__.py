"""The Hydra configs of rlcore (installed as package data; ``python train.py --help`` lists them)."""
