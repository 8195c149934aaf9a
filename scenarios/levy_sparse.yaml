# Grid-based Lévy flight (thesis ch. 4) for sparse targets: 4 quadrotors build a common truncated
# octahedral grid by consensus, then each round draw a direction uniform on the sphere and a
# power-law length p(l) ∝ l^-alpha, and fly to the grid vertex nearest the endpoint (eq. law1);
# detected targets are broadcast, and a vehicle stops when it knows all 3 are found (eq. law2).
# The thesis's shown run found its sparse targets in 47 steps.
# Run it:  swarm3d run scenarios/levy_sparse.yaml --frames
name: levy_sparse
seed: 1
dt: 0.01

region:
  size: [100, 100, 100]  # m

vehicles:
  count: 4
  profile: quadrotor
  placement:
    kind: uniform
    box: {min: [42, 42, 42], max: [58, 58, 58]}   # launched together: all within R_c (the
                                                # consensus needs a connected network)
    min_spacing: 4

comms:
  range: 30              # R_c, m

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
  method: grid_levy
  grid: truncated_octahedron
  vertex_set: covering   # every cell meeting M: a Lévy step lands on a gap cell beyond V∩M only rarely
  alpha: 2.0
  l_min_m: 5.0
  prefer_unvisited: true # redraw steps onto visited vertices: the laws "move to visit unvisited
                         # vertices" (proofs under eqs. law1, movingr); levy, neighbouring ignore it

stop:
  max_rounds: 8000
  max_seconds: 200000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# all 3 targets found, seconds_to_find_all 267-2858.
expect:
  success: true
  targets_found: 3
  seconds_to_find_all: {max: 10000}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
