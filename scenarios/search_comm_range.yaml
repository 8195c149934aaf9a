# Communication range and search time (thesis ch. 3): 6 quadrotors, 2 targets, the truncated
# octahedral grid. The thesis compares R_c/3, R_c and 3R_c: search time falls as R_c grows, up to
# a point. This file is the R_c = 60 m variant; the other two are the same run with
#   --set comms.range=20    (R_c/3: just above the 17.9 m TO neighbours need; a sparse graph, so
#                            the grid consensus may not converge; agents on different grids
#                            then share targets but not visited vertices)
#   --set comms.range=180   (3R_c: the whole 80 m region in range)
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
  vertex_set: covering
  stop_rule: known_count

stop:
  max_rounds: 1500
  max_seconds: 20000
