# Moving targets (thesis ch. 5): 2 quadrotors search with grid-based Lévy flight for 2 targets
# that each step pick a direction uniform on the sphere and a normal step length (eq. movingt),
# turning back when a step would leave the region. The thesis's shown run took 27 steps and grid
# Lévy beat the continuous Lévy walk (--set algorithm.method=levy).
# Run it:  swarm3d run scenarios/moving_targets.yaml --frames
name: moving_targets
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
  range: 30              # R_c, m

sensing:
  range: 10              # R_s, m
  detect: along_path     # ch. 5: a moving target is seen when it falls into the sensing
                         # sphere, at any moment of the flight

targets:
  moving:
    count: 2
    speed: 1             # m/s along a step
    step_mean: 10        # step length ~ N(10, 3) m
    step_sd: 3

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

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials (at
# e1dcd99, the physics table's run): both moving targets found, rounds_to_find_all 14-532.
expect:
  success: true
  targets_found: 2
  rounds_to_find_all: {max: 700}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
