# Communication range and search time (thesis ch. 3): 6 quadrotors, 2 targets, the truncated
# octahedral grid. The thesis compares R_c/3, R_c and 3R_c: search time falls as R_c grows, up to
# a point. This file is the R_c = 60 m variant; the other two are the same run with
#   --set comms.range=20    (R_c/3: just above the 17.9 m TO neighbours need; a sparse graph)
#   --set comms.range=180   (3R_c: the whole 80 m region in range)
# The grid consensus needs a connected network (the thesis's connectivity assumption, ch. 3), so
# every variant starts from the same deployment, connected at 20 m: each vehicle is drawn within
# 20 m of an earlier one, and holds there until its grid is frozen (consensus_motion:
# after_agreement; eq. cons4's moves of up to R_s would break links at 20 m). Drawn uniformly
# instead, 6 vehicles in 80 m are mostly split at 20 m: each part agrees on its own grid, and a
# part that finds both targets alone stops there, on its own grid.
# Run it:  swarm3d run scenarios/search_comm_range.yaml --set comms.range=20
name: search_comm_range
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
    connected_within: 20 # m: a connected start at the smallest R_c of the sweep

comms:
  range: 60              # R_c, m: the middle variant

sensing:
  range: 10              # R_s, m

targets:
  static:
    count: 2
    layout: uniform

algorithm:
  name: grid_search
  grid: truncated_octahedron
  neighbourhood: face
  vertex_set: inside     # the thesis's V∩M, widened to the cells beyond once all visited
  consensus_motion: after_agreement   # to the grid once it is agreed (see the top)
  stop_rule: known_count

stop:
  max_rounds: 1500
  max_seconds: 20000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# every target found, the stop correct, rounds_to_stop 16-145; grids then agree exactly (rebased on the standing grid).
expect:
  success: true
  targets_found: 2
  stop_correct: true
  rounds_to_stop: {max: 200}
  grid_mismatch_m: {max: 0.05}   # the agreement tolerance: the standing grid is taken exactly
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
