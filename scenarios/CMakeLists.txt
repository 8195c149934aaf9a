# swarm3d_scenarios: the YAML loader (the only yaml-cpp user), the runner and outputs;
# swarm3d: the command-line program.
