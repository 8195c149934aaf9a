# Controllers link no Bullet: they see only engine/ value types (swarm3d::core).
# One small library per algorithm family, so each builds and tests on its own;
# swarm3d_controllers (the registry) links them all.
