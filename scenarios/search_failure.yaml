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
  vertex_set: inside     # the thesis's V∩M, widened to the cells beyond once all visited
  stop_rule: known_count

stop:
  max_rounds: 1500
  max_seconds: 20000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# every target found, the stop correct, rounds_to_stop 16-112; grids then agree exactly (rebased on the standing grid).
expect:
  success: true
  targets_found: 3
  stop_correct: true
  rounds_to_stop: {max: 200}
  grid_mismatch_m: {max: 0.05}   # the agreement tolerance: the standing grid is taken exactly
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
