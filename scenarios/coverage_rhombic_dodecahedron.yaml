# Complete sensing coverage (thesis ch. 2) on the rhombic-dodecahedral grid: 175 quadrotors placed at random
# agree on a common grid by consensus (eqs. cons1, cons2), then spread into vacant neighbour
# vertices (eq. "random coverage") until every vertex inside the region is occupied.
# The region (80 x 80 x 45 m) is Table comp1's setting as near as a box gets: over random grid
# offsets (`swarm3d grids --region 80,80,45 --rs 10 --offsets 300`) it holds on average 100.7
# truncated-octahedral, 189.3 cubic, 146.3 hexagonal-prism and 145.9 rhombic-dodecahedral
# vertices, ratios to TO of 1.89 / 1.46 / 1.45 against the thesis's 1.72 / 1.40 / 1.42 (TO 100 /
# cube 172 / hexagonal prism 140 / rhombic dodecahedron 142 vertices; 17 / 28 / 23 / 22 steps).
# Every grid gets 1.2 vehicles per mean vertex. Compare the thesis's steps with the summary's
# spreading_steps (rounds after consensus). The rule is exclusive (one newcomer per vertex per
# round, a claim flown in the round after it is made); --set algorithm.rule=gradient sends spare
# vehicles down hop counts to the vacancies, --set algorithm.rule=literal runs the thesis's rule
# as written.
# Run it:  swarm3d run scenarios/coverage_rhombic_dodecahedron.yaml --frames
name: coverage_rhombic_dodecahedron
seed: 1
dt: 0.01

region:
  size: [80, 80, 45]     # m: about 100 truncated-octahedral vertices inside (R_s = 10 m)

vehicles:
  count: 175              # 1.2 x the 145.9 vertices the grid has on average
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

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials of this
# setting (at e1dcd99, the physics table's run): all 50 filled the grid, rounds_to_full 111-457
# (spreading_steps 200.1 on average), no contact, the closest surface gap 0.30 m, no round
# timeout.
expect:
  success: true
  occupancy: {min: 1}
  rounds_to_full: {max: 500}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
