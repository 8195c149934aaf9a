# The four random searches of thesis ch. 4 on the same sparse targets (the seed places them):
# grid_levy, levy (continuous, no grid), grid_normal and neighbouring (the ch. 3 search).
# The thesis's table, mean steps: Lévy 1300, grid Lévy 87, grid normal 125, neighbouring 300.
# This file runs method levy; the four levy_compare_*.yaml differ only in algorithm.method.
# Run it:  swarm3d batch scenarios/levy_compare_levy.yaml --trials 50
name: levy_compare_levy
seed: 1
dt: 0.01

region:
  size: [100, 100, 100]  # m

vehicles:
  count: 2
  profile: quadrotor
  placement:
    kind: uniform
    box: {min: [42, 42, 42], max: [58, 58, 58]}   # launched together: all within R_c (the
                                                # consensus needs a connected network)
    min_spacing: 4

comms:
  range: 30              # R_c, m (> 4/sqrt(5) R_s, thesis ch. 4)

sensing:
  range: 10              # R_s, m
  detect: at_vertices    # a target is seen from where a step ends, ||P_T - p_i(K)|| <= R_s
                         # (ch. 4, def. of detection); along_path also sees it en route

targets:
  static:
    count: 3
    layout: uniform      # sparse

algorithm:
  name: levy_search
  method: levy
  grid: truncated_octahedron
  vertex_set: covering   # every cell meeting M: a Lévy step lands on a gap cell beyond V∩M only rarely
  alpha: 2.0             # p(l) ∝ l^-alpha, 1 < alpha <= 3
  l_min_m: 5.0           # half of R_s: short draws snap to a neighbour vertex on the grid
  prefer_unvisited: true # redraw steps onto visited vertices: the laws "move to visit unvisited
                         # vertices" (proofs under eqs. law1, movingr); levy, neighbouring ignore it
  normal_mean_m: 20.0    # grid_normal step length ~ N(20, 10) m
  normal_sd_m: 10.0

stop:
  max_rounds: 8000
  max_seconds: 200000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# all 3 targets found, seconds_to_find_all 173-12691.
expect:
  success: true
  targets_found: 3
  seconds_to_find_all: {max: 15000}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
