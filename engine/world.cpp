#include "engine/world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/clock.h"
#include "engine/comm_graph.h"
#include "engine/physics.h"
#include "engine/proximity_sensor.h"
#include "engine/region.h"
#include "engine/rng.h"
#include "engine/target_sensor.h"
#include "engine/targets.h"
#include "engine/vehicle.h"
#include "engine/worker_pool.h"

namespace swarm3d::engine {

namespace {
// collision groups: walls meet vehicles; vehicles meet each other only with physical collisions
constexpr int kVehicleGroup = 1 << 6;
constexpr int kWallGroup = 1 << 7;
constexpr uint64_t kNever = std::numeric_limits<uint64_t>::max();

btVector3 ToBt(const Vec3& v) {
  return {static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z)};
}

uint64_t Mix(uint64_t h, uint64_t v) {
  uint64_t s = h ^ (v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
  return SplitMix64(s);
}
uint64_t Mix(uint64_t h, double v) { return Mix(h, std::bit_cast<uint64_t>(v)); }

void Validate(const WorldConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("world: " + what); };
  if (!(c.dt_s > 0.0) || !std::isfinite(c.dt_s)) fail("dt_s must be > 0");
  if (!(c.comms.range_m > 0.0)) fail("comms.range_m must be > 0");
  if (!(c.comms.loss >= 0.0 && c.comms.loss <= 1.0)) fail("comms.loss must be in [0, 1]");
  if (!(c.sensing.range_m >= 0.0)) fail("sensing.range_m must be >= 0");
  if (!(c.profile.radius_m > 0.0 && c.profile.mass_kg > 0.0))
    fail("profile radius and mass must be > 0");
  if (!(c.profile.v_min_m_s >= 0.0 && c.profile.v_min_m_s <= c.profile.v_max_m_s)) {
    fail("profile needs 0 <= v_min <= v_max");
  }
  for (const FailureAt& f : c.comms.failures.at) {
    if (f.id.value >= c.vehicle_count)
      fail("failure of unknown vehicle " + std::to_string(f.id.value));
  }
}
}  // namespace

struct World::Impl {
  Impl(const WorldConfig& config, const RoundRule& rules, unsigned threads);
  ~Impl();

  // the stages of a tick, in order
  void ApplyFailures();
  void Sense();
  void SenseProximity();
  void Communicate();
  void Decide(std::span<Agent* const> agents);
  void Actuate();
  void StepPhysics();
  void ReadBack();
  void DetectTargets(double time_s, uint64_t round);
  void DetectContacts();
  void DetectWallContacts();
  void MoveTargets(double end_time_s);
  void Record();

  void Fail(uint32_t i);

  WorldConfig config;
  Clock clock;
  Region region;

  // bullet: shared shapes, walls, the vehicles, and the world they are in (engine/physics.h),
  // which goes first, while its bodies still exist
  btSphereShape sphere;
  std::vector<std::unique_ptr<btBoxShape>> wall_shapes;
  std::vector<std::unique_ptr<btRigidBody>> wall_bodies;
  std::vector<Vehicle> vehicles;
  Physics physics{true};
  btDiscreteDynamicsWorld& dynamics = physics.world();

  Targets targets;
  Snapshot snapshot;  // holds the authoritative VehicleState of every vehicle
  uint32_t live = 0;
  bool all_done = false;

  // per-vehicle scratch and decision memory, all sized once
  std::vector<uint8_t> alive;
  std::vector<uint8_t> at_goal;
  std::vector<uint8_t> done;
  std::vector<Command> commands;
  std::vector<std::shared_ptr<const MessagePayload>> broadcasts;  // last round start
  std::vector<uint64_t> fail_tick;
  std::vector<Vec3> positions;  // of every vehicle as in the snapshot, packed for the grids
  std::vector<Observation> observations;

  // communication: graph of the round start and the inboxes it delivered (CSR by receiver)
  CommGraph graph;
  double comm_skin_m = 0.0;  // Verlet skin of the graph's candidate lists
  std::vector<Message> inbox;
  std::vector<uint32_t> inbox_offsets;
  Rng comms_rng;

  // sensing: the targets within R_s of each vehicle
  TargetSensor target_sensor;

  // proximity: every vehicle's sightings of the others and the walls, and their velocities
  ProximitySensor proximity;
  std::vector<Vec3> velocities;
  // wall contacts: the faces each vehicle touches (bit f for face f), for contact onsets
  std::vector<uint8_t> wall_touch;
  std::vector<uint64_t> wall_onsets;    // per worker chunk, summed after
  std::vector<double> chunk_farthest2;  // per worker chunk: the longest squared step (ReadBack)
  double max_step_m = 0.0;              // the farthest any vehicle moved in the last step

  // contacts: candidate pairs within r_i + r_j + slop, and the pairs in contact (i < j, sorted)
  double contact_slop_m = 0.0;
  CommGraph near_pairs;
  std::vector<std::pair<uint32_t, uint32_t>> contacts_now;
  std::vector<std::pair<uint32_t, uint32_t>> contacts_before;

  Rng failures_rng;
  uint32_t random_failures = 0;

  // the threads the per-vehicle stages run on (agents decide independently of each other), and
  // whether a tick runs faster on them or on this thread alone (measured, never changing a bit)
  WorkerPool workers;
  ParallelChooser chooser{workers};
  bool measured_threads = true;
};

World::Impl::Impl(const WorldConfig& config_in, const RoundRule& rules, unsigned threads)
    : config((Validate(config_in), config_in)),
      clock(config.dt_s, rules),
      region(config.region,
             Region::SafeThickness(config.wall_thickness_m, config.profile.v_max_m_s, config.dt_s)),
      sphere(static_cast<btScalar>(config.profile.radius_m)),
      targets(config.targets, config.region, config.seed, config.trial),
      comms_rng(config.seed, config.trial, StreamKind::kComms, 0),
      target_sensor(config.sensing.range_m, config.sensing.detect, config.vehicle_count,
                    std::max(1u, threads)),
      proximity(config.region,
                config.sensing.proximity_range_m > 0.0
                    ? config.sensing.proximity_range_m
                    : DefaultProximityRange(config.profile, config.avoidance.separation_margin_m),
                config.sensing.proximity_noise_m,
                std::max(1.0, 4.0 * config.profile.v_max_m_s * config.dt_s), config.seed,
                config.trial),
      failures_rng(config.seed, config.trial, StreamKind::kFailures, 0),
      workers(threads) {
  // six static box walls just outside the region
  for (const WallBox& w : region.walls()) {
    wall_shapes.push_back(std::make_unique<btBoxShape>(ToBt(w.half_extents_m)));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, wall_shapes.back().get());
    info.m_startWorldTransform.setOrigin(ToBt(w.center_m));
    info.m_friction = 0;
    info.m_restitution = 0;
    wall_bodies.push_back(std::make_unique<btRigidBody>(info));
    dynamics.addRigidBody(wall_bodies.back().get(), kWallGroup, kVehicleGroup);
  }

  // vehicles: one sphere body each, placed from the placement config
  const uint32_t n = config.vehicle_count;
  const std::vector<Pose> poses = PlaceVehicles(config);
  const int vehicle_mask = kWallGroup | (config.physical_collisions ? kVehicleGroup : 0);
  vehicles.reserve(n);
  positions.reserve(n);
  snapshot.vehicles.resize(n);
  // every body first, then into the world: Bullet's passes walk the bodies in id order, and
  // bodies allocated back to back (not between the world's own allocations) are read in sequence
  for (uint32_t i = 0; i < n; ++i)
    vehicles.emplace_back(config.profile, &sphere, poses[i], config.dt_s);
  for (uint32_t i = 0; i < n; ++i) {
    dynamics.addRigidBody(vehicles[i].body(), kVehicleGroup, vehicle_mask);
    VehicleState& s = snapshot.vehicles[i];
    s.id = VehicleId{i};
    s.pose = poses[i];
    s.pose.position_m = vehicles[i].BodyPosition();
    s.speed_m_s = 0.0;
    positions.push_back(s.pose.position_m);
  }
  live = n;
  comm_skin_m = std::max(0.1 * config.comms.range_m, 4.0 * config.profile.v_max_m_s * config.dt_s);
  contact_slop_m =
      std::max(0.2 * config.profile.radius_m, 2.0 * config.profile.v_max_m_s * config.dt_s);

  velocities.assign(n, Vec3{});
  wall_touch.assign(n, 0);
  alive.assign(n, 1);
  at_goal.assign(n, 0);
  done.assign(n, 0);
  commands.assign(n, Command{});
  broadcasts.assign(n, nullptr);
  observations.resize(n);
  inbox_offsets.assign(n + 1, 0);
  wall_onsets.assign(workers.threads(), 0);
  chunk_farthest2.assign(workers.threads(), 0.0);

  // failures at given times, as the first tick starting at or after the time
  fail_tick.assign(n, kNever);
  for (const FailureAt& f : config.comms.failures.at) {
    const double t = std::ceil(f.time_s / config.dt_s - 1e-9);
    const uint64_t tick = t <= 0.0 ? 0 : static_cast<uint64_t>(t);
    fail_tick[f.id.value] = std::min(fail_tick[f.id.value], tick);
  }

  snapshot.region = config.region;
  snapshot.sensing_range_m = config.sensing.range_m;
  snapshot.comm_range_m = config.comms.range_m;
  // what the sensors see where they start (time 0, round 0)
  DetectTargets(0.0, 0);
  snapshot.targets.assign(targets.states().begin(), targets.states().end());
}

// the Bullet world goes before its bodies (declared after them), all at once: removing 100 000
// bodies one by one is O(N²) in Bullet
World::Impl::~Impl() = default;

void World::Impl::Fail(uint32_t i) {
  alive[i] = 0;
  snapshot.vehicles[i].alive = false;
  snapshot.vehicles[i].speed_m_s = 0.0;
  broadcasts[i].reset();
  vehicles[i].Halt();
  --live;
}

void World::Impl::ApplyFailures() {
  const uint64_t now = clock.tick();
  for (uint32_t i = 0; i < alive.size(); ++i) {
    if (alive[i] && now >= fail_tick[i]) Fail(i);
  }
  // random hazard: each live vehicle fails this tick with probability 1 − exp(−rate·dt)
  const FailureConfig& f = config.comms.failures;
  if (f.random_rate_per_s <= 0.0 || random_failures >= f.random_max) return;
  const double p = 1.0 - std::exp(-f.random_rate_per_s * config.dt_s);
  for (uint32_t i = 0; i < alive.size() && random_failures < f.random_max; ++i) {
    if (alive[i] && failures_rng.Bernoulli(p)) {
      Fail(i);
      ++random_failures;
    }
  }
}

void World::Impl::Sense() {
  const bool round_start = clock.round_start();
  workers.For(
      observations.size(),
      [&](size_t i) {
        Observation& o = observations[i];
        o.time_s = clock.time_s();
        o.tick = clock.tick();
        o.round = clock.round();
        o.round_start = round_start;
        o.self = snapshot.vehicles[i];
        o.inbox = {};
        o.sightings = target_sensor.Sightings(static_cast<uint32_t>(i));
      },
      kMinParallelCheap);
}

void World::Impl::SenseProximity() {
  proximity.Sense(positions, velocities, alive, config.profile.radius_m, workers);
  workers.For(
      observations.size(),
      [&](size_t i) {
        observations[i].proximity = proximity.Vehicles(static_cast<uint32_t>(i));
        observations[i].walls = proximity.Walls(static_cast<uint32_t>(i));
      },
      kMinParallelCheap);
}

void World::Impl::Communicate() {
  // the graph among live vehicles at this round start
  graph.Update(positions, alive, config.comms.range_m, comm_skin_m, &snapshot.links, &workers);

  // each live vehicle hears its live neighbours' last round-start broadcasts, each message lost
  // independently with probability comms.loss; inbox in sender id order. slots are overwritten
  // in place, so an unchanged payload costs no reference-count traffic
  const double loss = config.comms.loss;
  const bool anyone_broadcast =
      std::any_of(broadcasts.begin(), broadcasts.end(), [](const auto& b) { return b != nullptr; });
  size_t m = 0;
  for (uint32_t i = 0; i < alive.size(); ++i) {
    inbox_offsets[i] = static_cast<uint32_t>(m);
    if (!alive[i] || !anyone_broadcast) continue;
    for (uint32_t j : graph.Neighbours(i)) {
      if (!broadcasts[j]) continue;
      if (loss > 0.0 && comms_rng.Bernoulli(loss)) continue;
      if (m == inbox.size()) inbox.emplace_back();
      inbox[m].from = VehicleId{j};
      inbox[m].payload = broadcasts[j];
      ++m;
    }
  }
  inbox_offsets[alive.size()] = static_cast<uint32_t>(m);
  inbox.resize(m);
  for (uint32_t i = 0; i < alive.size(); ++i) {
    observations[i].inbox = {inbox.data() + inbox_offsets[i], inbox.data() + inbox_offsets[i + 1]};
  }
}

void World::Impl::Decide(std::span<Agent* const> agents) {
  const bool round_start = clock.round_start();
  for (uint32_t i = 0; i < alive.size(); ++i) {
    if (alive[i] && agents[i] == nullptr) {
      throw std::invalid_argument("World::Tick: vehicle without an agent");
    }
  }
  // each agent reads its own observation and writes its own slots: any thread count, same bits
  workers.For(alive.size(), [&](size_t i) {
    if (!alive[i]) return;
    Decision d = agents[i]->Step(observations[i]);
    commands[i] = d.command;
    at_goal[i] = d.at_goal ? 1 : 0;
    done[i] = d.done ? 1 : 0;
    if (round_start) broadcasts[i] = std::move(d.broadcast);
  });
  bool every_done = live > 0;
  for (uint32_t i = 0; i < alive.size(); ++i) every_done = every_done && (!alive[i] || done[i]);
  all_done = every_done;
}

void World::Impl::Actuate() {
  // each vehicle sets only its own body
  workers.For(
      vehicles.size(),
      [&](size_t i) {
        if (alive[i]) {
          vehicles[i].Actuate(commands[i], config.dt_s, snapshot.vehicles[i]);
        } else {
          vehicles[i].Halt();
        }
      },
      kMinParallelCheap);
}

void World::Impl::StepPhysics() { physics.Step(config.dt_s); }

void World::Impl::ReadBack() {
  const double inv_dt = 1.0 / config.dt_s;
  // with the farthest any vehicle moved, per chunk (the largest is the same for any split)
  const unsigned chunks = workers.ForRanges(
      vehicles.size(),
      [&](unsigned chunk, size_t first, size_t last) {
        double farthest2 = 0.0;
        for (size_t i = first; i < last; ++i) {
          vehicles[i].ReadBack(config.dt_s, snapshot.vehicles[i]);
          const Vec3 p = snapshot.vehicles[i].pose.position_m;
          const Vec3 step = p - positions[i];
          farthest2 = std::max(farthest2, SquaredNorm(step));
          velocities[i] = step * inv_dt;
          positions[i] = p;
        }
        chunk_farthest2[chunk] = farthest2;
      },
      kMinParallelCheap);
  max_step_m =
      std::sqrt(*std::max_element(chunk_farthest2.begin(), chunk_farthest2.begin() + chunks));
}

void World::Impl::DetectTargets(double time_s, uint64_t round) {
  target_sensor.Sense(targets.states(), positions, alive, at_goal, time_s, round, workers);
}

void World::Impl::DetectContacts() {
  // a pair of bodies (failed ones included) comes into contact when closer than r_i + r_j and
  // stays in contact until it separates beyond r_i + r_j + slop (so contact jitter is one onset)
  const double touch_m = 2.0 * config.profile.radius_m;
  // the smallest gap between two vehicle surfaces so far, over the pairs the proximity sensor
  // found this tick (every pair of bodies closer than its range before the step)
  const double gap_m = proximity.SmallestGap(positions, config.profile.radius_m, max_step_m);
  snapshot.min_separation_m = std::min(snapshot.min_separation_m, gap_m);

  // no contact to follow, and a gap even between the closest of those pairs: no two bodies
  // touch, since a pair that touches now was within touch + 2·v_max·dt before the step
  const bool covered = proximity.range_m() >=
                       touch_m + 4.0 * config.profile.v_max_m_s * config.dt_s + contact_slop_m;
  if (covered && contacts_before.empty() && gap_m > 0.0) {
    DetectWallContacts();
    return;
  }
  near_pairs.Update(positions, {}, touch_m + contact_slop_m, touch_m, nullptr, &workers);
  contacts_now.clear();
  auto before = contacts_before.begin();
  for (uint32_t i = 0; i < near_pairs.size(); ++i) {
    for (uint32_t j : near_pairs.Neighbours(i)) {
      if (j < i) continue;
      // pairs come in ascending (i, j) order, as contacts_before is stored: merge the two
      const std::pair<uint32_t, uint32_t> pair{i, j};
      while (before != contacts_before.end() && *before < pair) ++before;
      const bool was_in_contact = before != contacts_before.end() && *before == pair;
      const bool touching = SquaredNorm(positions[j] - positions[i]) < touch_m * touch_m;
      if (touching && !was_in_contact) ++snapshot.collisions;
      if (touching || was_in_contact) contacts_now.push_back(pair);
    }
  }
  std::swap(contacts_now, contacts_before);
  DetectWallContacts();
}

void World::Impl::DetectWallContacts() {
  // wall contacts: a vehicle touches a face when its centre is within a radius of it, and stays
  // in contact until it is a slop away, so a vehicle pressed against a wall counts once
  const Box& box = config.region;
  const double r = config.profile.radius_m;
  const unsigned chunks = workers.ForRanges(
      positions.size(),
      [&](unsigned chunk, size_t first, size_t last) {
        uint64_t onsets = 0;
        for (size_t i = first; i < last; ++i) {
          const Vec3& p = positions[i];
          const double faces[6] = {p.x - box.min.x, box.max.x - p.x, p.y - box.min.y,
                                   box.max.y - p.y, p.z - box.min.z, box.max.z - p.z};
          uint8_t touch = 0;
          for (int f = 0; f < 6; ++f) {
            const bool was = (wall_touch[i] >> f) & 1u;
            const bool now = faces[f] < r + 1e-6;
            if (now && !was) ++onsets;
            if (now || (was && faces[f] < r + contact_slop_m))
              touch |= static_cast<uint8_t>(1u << f);
          }
          wall_touch[i] = touch;
        }
        wall_onsets[chunk] = onsets;
      },
      kMinParallelCheap);
  for (unsigned c = 0; c < chunks; ++c) snapshot.wall_contacts += wall_onsets[c];
}

void World::Impl::MoveTargets(double end_time_s) { targets.Move(config.dt_s, end_time_s); }

void World::Impl::Record() {
  bool all_at_goal = true;
  for (uint32_t i = 0; i < alive.size(); ++i)
    all_at_goal = all_at_goal && (!alive[i] || at_goal[i]);
  clock.EndTick(all_at_goal);
  snapshot.round_timeouts = clock.timeouts();
  snapshot.tick = clock.tick();
  snapshot.time_s = clock.time_s();
  snapshot.round = clock.round();
  snapshot.targets.assign(targets.states().begin(), targets.states().end());
}

World::World(const WorldConfig& config, const RoundRule& rounds, unsigned threads)
    : impl_(std::make_unique<Impl>(config, rounds, threads)) {}

World::~World() = default;

void World::set_measured_threads(bool measured) {
  impl_->measured_threads = measured;
  impl_->workers.set_parallel(true);
}

void World::Tick(std::span<Agent* const> agents) {
  if (agents.size() != impl_->vehicles.size()) {
    throw std::invalid_argument("World::Tick: one agent per vehicle is needed");
  }
  Impl& w = *impl_;
  const uint64_t round = w.clock.round();
  const double end_time_s = static_cast<double>(w.clock.tick() + 1) * w.config.dt_s;
  if (w.measured_threads) w.chooser.Begin();
  w.ApplyFailures();
  w.Sense();
  w.SenseProximity();
  if (w.clock.round_start()) w.Communicate();
  w.Decide(agents);
  w.Actuate();
  w.StepPhysics();
  w.ReadBack();
  w.DetectTargets(end_time_s, round);
  w.DetectContacts();
  w.MoveTargets(end_time_s);
  w.Record();
  if (w.measured_threads) w.chooser.End();
}

const Snapshot& World::snapshot() const { return impl_->snapshot; }
double World::time_s() const { return impl_->clock.time_s(); }
uint64_t World::tick() const { return impl_->clock.tick(); }
uint64_t World::rounds_completed() const { return impl_->clock.round(); }
bool World::round_ended() const { return impl_->clock.round_ended(); }
bool World::all_done() const { return impl_->all_done; }
uint32_t World::live_count() const { return impl_->live; }
const WorldConfig& World::config() const { return impl_->config; }

void World::ReleaseIntruders() {
  impl_->targets.ReleaseIntruders();
  impl_->snapshot.targets.assign(impl_->targets.states().begin(), impl_->targets.states().end());
}

uint64_t World::StateHash() const {
  const Snapshot& s = impl_->snapshot;
  uint64_t h = Mix(0x5157'4152'4d33'4400ull, s.tick);
  h = Mix(h, s.round);
  for (const VehicleState& v : s.vehicles) {
    h = Mix(h, v.pose.position_m.x);
    h = Mix(h, v.pose.position_m.y);
    h = Mix(h, v.pose.position_m.z);
    h = Mix(h, v.pose.yaw_rad);
    h = Mix(h, v.pose.pitch_rad);
    h = Mix(h, v.speed_m_s);
    h = Mix(h, static_cast<uint64_t>(v.alive));
  }
  for (const TargetState& t : s.targets) {
    h = Mix(h, t.position_m.x);
    h = Mix(h, t.position_m.y);
    h = Mix(h, t.position_m.z);
    h = Mix(h, static_cast<uint64_t>(t.found));
  }
  return h;
}

}  // namespace swarm3d::engine
