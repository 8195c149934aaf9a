# Moving targets with failures (thesis ch. 5): 4 quadrotors search with grid-based Lévy flight
# for 2 moving targets; vehicles 1 and 3 fail 30 s and 60 s in. The other two still find both.
# Run it:  swarm3d run scenarios/moving_failure.yaml --frames
name: moving_failure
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
  failures:
    at:
      - {id: 1, time: 30}  # s
      - {id: 3, time: 60}

sensing:
  range: 10              # R_s, m
  detect: along_path     # ch. 5: a moving target is seen when it falls into the sensing
                         # sphere, at any moment of the flight

targets:
  moving:
    count: 2
    speed: 1
    step_mean: 10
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

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# both moving targets found, rounds_to_find_all 8-352.
expect:
  success: true
  targets_found: 2
  rounds_to_find_all: {max: 500}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
