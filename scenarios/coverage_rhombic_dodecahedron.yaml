# Complete sensing coverage (thesis ch. 2) on the rhombic-dodecahedral grid: 180 quadrotors placed at random
# agree on a common grid by consensus (eqs. cons1, cons2), then spread into vacant neighbour
# vertices (eq. "random coverage") until every vertex inside the region is occupied.
# The region's volume holds on average 100 truncated-octahedral cells (V / cell volume), as in
# the thesis's Table comp1 (TO 100 / cube 172 / hexagonal prism 140 / rhombic dodecahedron 142
# vertices; 17 / 28 / 23 / 22 steps): compare those steps with the summary's spreading_steps
# (rounds after consensus). The rule is exclusive (one newcomer per vertex per round, a claim
# flown in the round after it is made); --set algorithm.rule=gradient sends spare vehicles down
# hop counts to the vacancies, --set algorithm.rule=literal runs the thesis's rule as written.
# Run it:  swarm3d run scenarios/coverage_rhombic_dodecahedron.yaml --frames
name: coverage_rhombic_dodecahedron
seed: 1
dt: 0.01

region:
  size: [66, 66, 66]     # m: 287,000 m^3, about 100 truncated-octahedral cells of R_s = 10 m

vehicles:
  count: 180
  profile: quadrotor     # hovers (v_min = 0), v_max = 5 m/s
  placement:
    kind: uniform
    min_spacing: 2

comms:
  range: 40              # R_c, m: >= twice the farthest neighbour, so rival claimants hear each other

sensing:
  range: 10              # R_s, m: each grid cell's circumradius

algorithm:
  name: coverage
  grid: rhombic_dodecahedron
  set: inside            # the thesis's V ∩ M; covering adds the cells that meet the walls
  neighbourhood: face
  rule: exclusive

stop:
  max_rounds: 2000
  max_seconds: 20000

# What `swarm3d check` holds this scenario to. Measured with physics on over 10 trials:
# 9 filled the grid (rounds_to_full 46-369); one reached 99.4 % in 2 000 rounds. Trial 0 fills it.
expect:
  success: true
  occupancy: {min: 1}
  rounds_to_full: {max: 500}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
