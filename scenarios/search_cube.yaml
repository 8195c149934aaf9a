# Grid random search (thesis ch. 3) on the cubic grid: 6 quadrotors agree on a
# common grid by consensus (eq. cons3), then each round move to an unvisited neighbour vertex,
# sharing visited vertices and detected targets with neighbours within R_c (eq. search).
# The baseline of search_truncated_octahedron.yaml (the thesis: TO about 28 % shorter).
# Stop rules: known_count (stop when 2 targets are known found, eq. stop2) is set here;
# --set algorithm.stop_rule=unknown_count searches until every vertex is known visited (eq. stop1).
# Run it:  swarm3d run scenarios/search_cube.yaml --frames
name: search_cube
seed: 1
dt: 0.01

region:
  size: [80, 80, 80]     # m

vehicles:
  count: 6
  profile: quadrotor     # hovers (v_min = 0), v_max = 5 m/s
  placement:
    kind: uniform
    min_spacing: 4

comms:
  range: 60              # R_c, m: 6 vehicles in 80 m stay connected while they agree on a grid

sensing:
  range: 10              # R_s, m: each grid cell's circumradius
  detect: along_path     # at_vertices counts only at arrivals, as the thesis did

targets:
  static:
    count: 2
    layout: uniform

algorithm:
  name: grid_search
  grid: cube
  neighbourhood: face    # the 6 face-adjacent cells; nearest | index27 change the results
  vertex_set: inside     # the thesis's V∩M; its gaps at the walls are searched once it is all visited
  stop_rule: known_count

stop:
  max_rounds: 1500
  max_seconds: 20000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials (at
# e1dcd99, the physics table's run): every target found, the stop correct, rounds_to_stop 14-201
# (one trial past 149); grids then agree exactly (rebased on the standing grid).
expect:
  success: true
  targets_found: 2
  stop_correct: true
  rounds_to_stop: {max: 300}
  grid_mismatch_m: {max: 0.05}   # the agreement tolerance: the standing grid is taken exactly
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
