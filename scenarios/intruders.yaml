# Intruder detection (thesis ch. 2): 150 quadrotors cover the region on the truncated-octahedral
# grid (as coverage_truncated_octahedron.yaml, but with the covering vertex set, so no point of
# the region is left farther than R_s from a vertex) while 4 intruders fly in from outside on
# straight lines once the coverage is full (targets.intruders.enter: after_coverage). The summary
# lists when each intruder came inside (intruder_entry_s), when it was first detected
# (intruder_first_detect_s) and the time between (intruder_detect_delay_s; -1 if never); the run
# ends once coverage is full and all are seen.
# The rule is gradient: with 150 vehicles for about 142 covering vertices there are few spare
# vehicles, and the random rule's end game (the last vacancies far from them) crawls past 4 000
# rounds; the gradient rule sends the spare vehicles down hop counts to the vacancies.
# Run it:  swarm3d run scenarios/intruders.yaml --frames
name: intruders
seed: 1
dt: 0.01

region:
  size: [56, 56, 56]     # m

vehicles:
  count: 150
  profile: quadrotor
  placement:
    kind: uniform
    min_spacing: 2

comms:
  range: 40              # R_c, m

sensing:
  range: 10              # R_s, m

targets:
  intruders:
    count: 4
    speed: 0.3           # m/s, straight through the region
    enter: after_coverage  # they set off from outside once every vertex is held

algorithm:
  name: coverage
  grid: truncated_octahedron
  set: covering
  neighbourhood: face
  rule: gradient         # holders stay, spare vehicles follow hop counts to the vacancies

stop:
  max_rounds: 4000
  max_seconds: 20000

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials: all 50
# filled the grid and saw every intruder, in 18.1 spreading steps on average (rounds_to_full
# 29.1, 22-42), no contact, closest gap 0.18 m; in 8 trials a round ended by its timeout. With
# four kinds of stall behind them removed (be3a310, 06eef4c, and the step aside chosen by the
# time to turn onto it as well), and a vehicle that brakes while its heading still points into
# another's velocity obstacle, 50 trials: all filled, none with a round timeout, no contact,
# closest gap 0.26 m, mean simulated time 201 s (241 s before). With the holders of one vertex
# parting while the grids still move, vertices beyond a wall held 1.5 m from it and turns that
# cross a boundary (e1dcd99), 50 trials: all filled, no timeout, no contact, closest gap 0.30 m,
# mean simulated time 141.8 s against 121.6 s with both physics and avoidance off (1.17x).
expect:
  success: true
  occupancy: {min: 1}
  rounds_to_full: {max: 100}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
