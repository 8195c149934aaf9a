# Grid-based Lévy flight (thesis ch. 4) for clustered targets: 4 quadrotors, 3 targets scattered
# (sd 15 m) about one cluster centre. The thesis's shown run found them in 15 steps; its figures
# vary 3/5/7 vehicles (--set vehicles.count=N) and 4/6/8 targets (--set targets.static.count=N),
# and --set algorithm.method=levy|grid_normal|neighbouring gives the other three searches.
# Run it:  swarm3d run scenarios/levy_clustered.yaml --frames
name: levy_clustered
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
    layout: clustered
    clusters: 1
    spread: 15           # m, sd about the cluster centre: wider than R_s, so each target
                         # needs its own sighting (at 5 m one sighting finds the whole cluster)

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
# all 3 targets found, seconds_to_find_all 82-3647.
expect:
  success: true
  targets_found: 3
  seconds_to_find_all: {max: 20000}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
