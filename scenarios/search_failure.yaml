# Robustness to failure (thesis ch. 3): 6 quadrotors search the truncated octahedral grid for 3
# targets and vehicle 2 fails 40 s in (it stops moving and broadcasting). The others keep the
# visited vertices it shared and search its share too, so every target is still found.
# Run it:  swarm3d run scenarios/search_failure.yaml --frames
name: search_failure
seed: 1
dt: 0.01

region:
  size: [80, 80, 80]     # m

vehicles:
  count: 6
  profile: quadrotor
  placement:
    kind: uniform
    min_spacing: 4

comms:
  range: 60              # R_c, m
  failures:
    at:
      - {id: 2, time: 40}  # s, mid-search

sensing:
  range: 10              # R_s, m

targets:
  static:
    count: 3
    layout: uniform

algorithm:
  name: grid_search
  grid: truncated_octahedron
  neighbourhood: face
  vertex_set: covering
  stop_rule: known_count

stop:
  max_rounds: 1500
  max_seconds: 20000
