# Formation building (thesis ch. 6, Fig. "random formation"): six fixed-wing UAVs start at random
# positions and headings, agree by consensus on a heading, a speed and a centre (eq. 10), and
# fly a random 3D configuration (slots drawn from the seed, at least 20 m apart) along it.
# Run it:  swarm3d run scenarios/formation_random_6.yaml --frames
name: formation_random_6
seed: 1
dt: 0.01                   # T_s of the thesis's Table "parameter"

region:                    # large: the formation keeps flying at the agreed speed v_0
  min: [-1000, -1000, -300]
  max: [1000, 1000, 300]

vehicles:
  count: 6
  profile: fixed_wing      # V_min 2, V_max 8 m/s, U_max 2 rad/s (the thesis's table)
  placement:
    kind: uniform
    box: {min: [-30, -30, -10], max: [30, 30, 10]}
    min_spacing: 5
    heading: random

comms:
  range: 100               # R_c

algorithm:
  name: formation
  configuration: random    # n slots uniform in a cube, at least spacing_m apart, seeded
  spacing_m: 20
  random_extent_m: 60      # side of the cube; keeps the formation within R_c
  c0: 10                   # eq. 12: c_0 > 2 V_max / u_max = 8
  boundary_layer: 0.5      # m; 0 = the thesis's pure switching, which limit-cycles in speed
                           # under the fixed wing's 3 m/s² acceleration limit
  comm_period: 0.01        # a consensus round every T_s
  tolerance_m: 1.0         # converged: every pair error below 1 m ...
  hold_s: 5                # ... and every heading within 0.1 rad, for 5 s

stop:
  max_rounds: 12000        # rounds are every 0.01 s
  max_seconds: 120

render:
  every_seconds: 0.5       # a frame every half simulated second (rounds are every 0.01 s)
  # camera: follow, the default for formations (the region is large; the swarm is kept in view)

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# all converged, max_error_m 0.003-0.093, time_to_converge_s 13.0-23.7.
expect:
  seeds: 10
  success_rate: 1
  max_error_m: {max: 0.15}
  time_to_converge_s: {max: 40}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
