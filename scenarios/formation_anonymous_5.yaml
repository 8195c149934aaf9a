# Formation building with anonymous robots (thesis ch. 6.4) in 3D: five fixed-wing UAVs that do
# not know their slot build the square pyramid of formation_3d_5 by the random permutation rule
# (eq. 41); the configuration graph g is derived (the smallest radius that connects the slots).
# Run it:  swarm3d run scenarios/formation_anonymous_5.yaml --frames
name: formation_anonymous_5
seed: 1
dt: 0.01                   # T_s of the thesis's Table "parameter"

region:                    # large: the formation keeps flying at the agreed speed v_0
  min: [-1000, -1000, -300]
  max: [1000, 1000, 300]

vehicles:
  count: 5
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
  configuration: list      # a square pyramid: four level slots 30 m apart and an apex above
  slots: [15, 15, -6,  15, -15, -6,  -15, -15, -6,  -15, 15, -6,  0, 0, 24]
  anonymous: true
  lambda: 20
  permutation_every: 10
  initial_slot: random
  permutation_rule: escape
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
# all converged, max_error_m 0.053-0.109, time_to_converge_s 9.3-27.6.
expect:
  seeds: 10
  success_rate: 1
  max_error_m: {max: 0.15}
  time_to_converge_s: {max: 40}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
