# Rendezvous: 20 quadrotors scattered in a 100 m box agree on a meeting point by consensus
# (thesis eq. cons1: each round a vehicle averages its own estimate with its neighbours') and
# fly there. With a connected comm graph every estimate converges to one point and all meet.
# Run it:  swarm3d run scenarios/rendezvous.yaml --frames
# Every key and its default: the table at the top of scenarios/loader.cpp.
name: rendezvous
seed: 1                  # same seed -> bit-identical run
dt: 0.01                 # physics tick, s (the thesis's T_s)

region:
  size: [100, 100, 100]  # m; the walls are Bullet boxes, nobody leaves

vehicles:
  count: 20
  profile: quadrotor     # hovers and turns in place (v_min = 0, v_max = 5 m/s)
  placement:
    kind: uniform        # uniform in the box below, yaw random
    box: {min: [15, 15, 20], max: [85, 85, 80]}
    min_spacing: 4       # m between starting positions

comms:
  range: 45              # R_c, m: ample for 20 vehicles ~25 m apart, so the graph is connected
  loss: 0.0              # probability that one message to one neighbour is lost

sensing:
  range: 10              # R_s, m (drawn as spheres; rendezvous itself does not sense)

algorithm:
  name: rendezvous
  comm_period_s: 0.5     # a round (consensus update + broadcast) every 0.5 s
  meet_radius_m: 5.0     # met: every vehicle and estimate within 5 m of their centre

stop:
  max_rounds: 400        # a safety net; the run ends when the vehicles have met
  max_seconds: 200

render:
  size: [1280, 720]
  every_rounds: 1        # one frame per round (2 per simulated second)
  camera: orbit

# What `swarm3d check` holds this scenario to. Measured with physics on over 50 trials:
# 49 met (time_to_meet_s 9-14.5 s); in one the vehicles never formed a connected network.
expect:
  seeds: 10
  success_rate: {min: 0.9}
  time_to_meet_s: {median: {max: 15}}
  collisions: 0
  wall_contacts: 0
  round_timeouts: 0
  min_separation_m: {min: 0.15}   # surface gap (m); the margin kept is 0.3
