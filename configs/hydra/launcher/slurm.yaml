# An example SLURM set-up, on top of hydra-submitit-launcher's submitit_slurm: edit the partition
# and resources for your cluster, then
#   python train.py -m hydra/launcher=slurm algo=fd,cmaes seed='range(20)'
#   python train.py -m experiment=bocsi_csato hydra/launcher=slurm
# Each job is one SLURM array task. A job that is preempted or hits its time limit is requeued
# (up to max_num_timeout times) and continues from the checkpoint in its run directory.
defaults:
  - submitit_slurm

partition: cpu
timeout_min: 60
cpus_per_task: 2
mem_gb: 4
max_num_timeout: 3
array_parallelism: 100
setup: []   # shell lines run before each job, e.g. ["source .venv/bin/activate"]
