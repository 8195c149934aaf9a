// The module's world side: a World stepped from Python (tick, round, run to the stop rule), its
// snapshots as read-only NumPy arrays, and agents written in Python. A Python agent sees what a
// C++ agent sees (an Observation: own state, inbox, sightings, proximity) and returns a goal
// point or a command; both go through the same guidance and collision avoidance as the C++
// agents' (controllers/guidance.h), so Python controllers fly the same physical vehicles.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/guidance.h"
#include "engine/world.h"
#include "python/convert.h"
#include "python/module.h"

namespace swarm3d::python {
namespace {

using engine::Vec3;

/// What a Python agent broadcasts: any Python object, shared by its receivers.
struct PyPayload final : engine::MessagePayload {
  explicit PyPayload(py::object d) : data(std::move(d)) {}
  ~PyPayload() override {
    // the last receiver may let go in C++ code; the reference is dropped under the GIL
    py::gil_scoped_acquire gil;
    data.dec_ref();
    data.release();
  }
  py::object data;
};

/// The agent's fixed facts, as Python reads them.
struct PyContext {
  engine::AgentContext context;
  double arrival_radius_m = 0.0;
  double safety_distance_m = 0.0;
  double station_spacing_m = 0.0;
  uint64_t stream_seed = 0;  ///< a seed for the agent's own random stream (seed, trial, id)
};

/// A copy of one tick's Observation (its spans point into the World, valid only during Step).
struct PyObservation {
  explicit PyObservation(const engine::Observation& o)
      : time_s(o.time_s),
        tick(o.tick),
        round(o.round),
        round_start(o.round_start),
        self(o.self),
        inbox(o.inbox.begin(), o.inbox.end()),
        sightings(o.sightings.begin(), o.sightings.end()),
        proximity(o.proximity.begin(), o.proximity.end()),
        walls(o.walls.begin(), o.walls.end()) {}
  double time_s;
  uint64_t tick;
  uint64_t round;
  bool round_start;
  engine::VehicleState self;
  std::vector<engine::Message> inbox;
  std::vector<engine::TargetSighting> sightings;
  std::vector<engine::ProximitySighting> proximity;
  std::vector<engine::WallSighting> walls;
};

/// What a Python agent returns; at most one of goal and command.
struct PyDecision {
  std::optional<Vec3> goal;
  std::optional<engine::Command> command;
  std::optional<bool> at_goal;
  bool done = false;
  py::object broadcast = py::none();
};

/// Drives one vehicle from a Python object with reset(context) and step(observation).
class PythonAgent final : public engine::Agent {
 public:
  explicit PythonAgent(py::object agent) : agent_(std::move(agent)) {}

  void Reset(const engine::AgentContext& context) override {
    controllers::GuidanceParams params;
    if (py::hasattr(agent_, "guidance")) {
      const py::object attr = agent_.attr("guidance");
      if (!py::isinstance<py::dict>(attr)) {
        throw py::type_error("guidance: a dict such as {\"arrival_tolerance_m\": 0.5}");
      }
      const py::dict g = attr.cast<py::dict>();
      for (const auto& [key, value] : g) {
        const std::string k = key.cast<std::string>();
        const double v = value.cast<double>();
        if (k == "arrival_tolerance_m") {
          params.arrival_tolerance_m = v;
        } else if (k == "heading_gain") {
          params.heading_gain = v;
        } else if (k == "loiter_radius_m") {
          params.loiter_radius_m = v;
        } else if (k == "cruise_speed_m_s") {
          params.cruise_speed_m_s = v;
        } else {
          throw py::value_error("guidance: unknown key " + k +
                                " (arrival_tolerance_m, heading_gain, loiter_radius_m, "
                                "cruise_speed_m_s)");
        }
      }
    }
    guidance_ = controllers::Guidance(context.profile, params, context.avoidance, context.dt_s);
    every_tick_ = !py::hasattr(agent_, "every_tick") || agent_.attr("every_tick").cast<bool>();
    step_ = agent_.attr("step");
    last_.reset();
    PyContext c;
    c.context = context;
    c.arrival_radius_m = guidance_.ArrivalRadius();
    c.safety_distance_m = guidance_.avoidance().SafetyDistance();
    c.station_spacing_m = guidance_.StationSpacing();
    c.stream_seed = context.Stream().Next();
    agent_.attr("reset")(c);
  }

  engine::Decision Step(const engine::Observation& observation) override {
    // an agent that decides at round starts only keeps flying its last decision between them
    if (every_tick_ || observation.round_start || !last_) {
      const py::object r = step_(PyObservation(observation));
      if (r.is_none()) {
        last_ = PyDecision{};
      } else if (py::isinstance<PyDecision>(r)) {
        last_ = r.cast<PyDecision>();
      } else {
        throw py::type_error("step() returned " + py::repr(r).cast<std::string>() +
                             "; an agent returns a swarm3d.Decision or None");
      }
      engine::Decision d = Apply(observation, *last_);
      if (!last_->broadcast.is_none()) {
        d.broadcast = std::make_shared<const PyPayload>(last_->broadcast);
        last_->broadcast = py::none();  // sent once, at the round start it was made for
      }
      return d;
    }
    return Apply(observation, *last_);
  }

 private:
  engine::Decision Apply(const engine::Observation& o, const PyDecision& p) const {
    engine::Decision d;
    d.done = p.done;
    if (p.goal) {
      bool arrived = false;
      d.command = guidance_.Fly(o, *p.goal, arrived);
      d.at_goal = p.at_goal.value_or(arrived);
    } else {
      // a command (or none: hold still) still passes the collision-avoidance filter
      d.command = guidance_.avoidance().Filter(o, p.command.value_or(engine::Command{}));
      d.at_goal = p.at_goal.value_or(true);
    }
    return d;
  }

  py::object agent_;
  py::object step_;
  controllers::Guidance guidance_;
  bool every_tick_ = true;
  std::optional<PyDecision> last_;
};

/// A World stepped from Python: the scenario's run (its algorithm judges it, its stop rule ends
/// it), with Python agents in place of the algorithm's where given.
class PyWorld {
 public:
  PyWorld(const PyScenario& s, const py::object& agents) {
    const uint32_t n = s.scenario.world.vehicle_count;
    std::vector<py::object> by_id(n, py::none());
    if (py::isinstance<py::dict>(agents)) {
      for (const auto& [key, value] : agents.cast<py::dict>()) {
        const auto id = key.cast<int64_t>();
        if (id < 0 || id >= n) throw py::value_error("agents: no vehicle " + std::to_string(id));
        by_id[static_cast<size_t>(id)] = py::reinterpret_borrow<py::object>(value);
      }
    } else if (py::isinstance<py::list>(agents) || py::isinstance<py::tuple>(agents)) {
      const py::sequence seq = agents.cast<py::sequence>();
      if (py::len(seq) != n) {
        throw py::value_error("agents: " + std::to_string(py::len(seq)) + " for " +
                              std::to_string(n) + " vehicles");
      }
      for (uint32_t i = 0; i < n; ++i) by_id[i] = seq[i];
    } else if (!agents.is_none()) {
      if (!PyCallable_Check(agents.ptr())) {
        throw py::type_error("agents: a list, a dict {id: agent}, a callable id -> agent, or None");
      }
      for (uint32_t i = 0; i < n; ++i) by_id[i] = agents(i);
    }
    for (uint32_t i = 0; i < n; ++i) {
      if (by_id[i].is_none()) continue;
      if (!py::hasattr(by_id[i], "step") || !py::hasattr(by_id[i], "reset")) {
        throw py::type_error("agents: vehicle " + std::to_string(i) +
                             "'s agent has no reset(context) and step(observation)");
      }
      python_agents_ = true;
    }
    agents_ = by_id;
    run_ = std::make_unique<scenarios::ScenarioRun>(
        s.scenario, RunOptionsInMemory(),
        [&](engine::VehicleId id) -> std::unique_ptr<engine::Agent> {
          if (agents_[id.value].is_none()) return nullptr;
          return std::make_unique<PythonAgent>(agents_[id.value]);
        });
  }

  /// n ticks, or fewer when the run stops; true once it has stopped.
  bool Tick(uint64_t n) {
    return Advance([&] {
      for (uint64_t i = 0; i < n; ++i) {
        if (run_->Tick()) return;
      }
    });
  }
  /// Ticks to the end of the current round (or the stop); true once stopped.
  bool Round() {
    return Advance([&] {
      while (!run_->Tick() && !run_->world().round_ended()) {
      }
    });
  }
  /// Ticks to the stop rule, then Finish. Between stretches of ticks it looks at Python's
  /// signal handlers, so Ctrl-C stops a long run (KeyboardInterrupt; the World stays usable).
  py::object Run() {
    while (!Tick(500)) {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return Finish();
  }
  py::object Finish() {
    Usable();
    if (result_.is_none()) result_ = ResultObject(run_->Finish());
    return result_;
  }

  const scenarios::ScenarioRun& run() const { return *run_; }
  bool finished() const { return !result_.is_none(); }

 private:
  static scenarios::RunOptions RunOptionsInMemory() {
    scenarios::RunOptions options;
    options.allow_frames = false;
    return options;
  }

  void Usable() const {
    if (!broken_.empty()) throw std::runtime_error("this World is broken: " + broken_);
  }

  template <typename Work>
  bool Advance(Work&& work) {
    Usable();
    if (finished()) throw std::runtime_error("this World's run is finished");
    try {
      if (python_agents_) {
        work();  // Python agents are called inside the tick: the GIL stays held
      } else {
        py::gil_scoped_release release;
        work();
      }
    } catch (const std::exception& e) {
      // a tick cut off half-way leaves the world between two states: no further ticks
      broken_ = "tick " + std::to_string(run_->world().tick()) + " raised " + e.what();
      throw;
    }
    return run_->stopped();
  }

  std::vector<py::object> agents_;
  bool python_agents_ = false;
  std::unique_ptr<scenarios::ScenarioRun> run_;
  std::string broken_;
  py::object result_ = py::none();
};

py::dict ProfileDict(const engine::VehicleProfile& p) {
  py::dict d;
  d["name"] = p.name;
  d["medium"] = p.medium == engine::Medium::kAir ? "air" : "water";
  d["radius_m"] = p.radius_m;
  d["mass_kg"] = p.mass_kg;
  d["v_min_m_s"] = p.v_min_m_s;
  d["v_max_m_s"] = p.v_max_m_s;
  d["q_max_rad_s"] = p.q_max_rad_s;
  d["r_max_rad_s"] = p.r_max_rad_s;
  d["u_max_rad_s"] = p.u_max_rad_s;
  d["a_max_m_s2"] = p.a_max_m_s2;
  d["pitch_limit_rad"] = p.pitch_limit_rad;
  return d;
}

/// A snapshot as read-only arrays, built once when asked for.
py::dict SnapshotDict(const engine::Snapshot& s) {
  using engine::VehicleState;
  py::dict d;
  d["time_s"] = s.time_s;
  d["tick"] = s.tick;
  d["round"] = s.round;
  d["region"] = py::make_tuple(ToArray(s.region.min), ToArray(s.region.max));
  d["positions"] = PointsArray(s.vehicles, [](const VehicleState& v) { return v.pose.position_m; });
  d["headings"] =
      PointsArray(s.vehicles, [](const VehicleState& v) { return engine::Centreline(v.pose); });
  d["yaw"] = ScalarArray<double>(s.vehicles, [](const VehicleState& v) { return v.pose.yaw_rad; });
  d["pitch"] =
      ScalarArray<double>(s.vehicles, [](const VehicleState& v) { return v.pose.pitch_rad; });
  d["speeds"] = ScalarArray<double>(s.vehicles, [](const VehicleState& v) { return v.speed_m_s; });
  d["path_lengths"] =
      ScalarArray<double>(s.vehicles, [](const VehicleState& v) { return v.path_length_m; });
  d["alive"] = ScalarArray<bool>(s.vehicles, [](const VehicleState& v) { return v.alive; });
  d["links"] =
      ReadOnlyArray<uint32_t>({static_cast<py::ssize_t>(s.links.size()), 2}, [&](uint32_t* out) {
        for (const auto& [i, j] : s.links) {
          *out++ = i;
          *out++ = j;
        }
      });
  d["target_positions"] =
      PointsArray(s.targets, [](const engine::TargetState& t) { return t.position_m; });
  d["targets_found"] =
      ScalarArray<bool>(s.targets, [](const engine::TargetState& t) { return t.found; });
  d["collisions"] = s.collisions;
  d["wall_contacts"] = s.wall_contacts;
  d["min_separation_m"] = s.min_separation_m;
  return d;
}

py::list InboxList(const PyObservation& o) {
  py::list messages;
  for (const engine::Message& m : o.inbox) {
    const auto* p = dynamic_cast<const PyPayload*>(m.payload.get());
    messages.append(py::make_tuple(m.from.value, p != nullptr ? p->data : py::none()));
  }
  return messages;
}

}  // namespace

void BindWorld(py::module_& m) {
  py::class_<PyContext>(m, "Context", "What an agent knows of itself and its deployment.")
      .def_property_readonly("id", [](const PyContext& c) { return c.context.id.value; })
      .def_property_readonly("vehicle_count",
                             [](const PyContext& c) { return c.context.vehicle_count; })
      .def_property_readonly("profile",
                             [](const PyContext& c) { return ProfileDict(c.context.profile); })
      .def_property_readonly("region",
                             [](const PyContext& c) {
                               return py::make_tuple(ToArray(c.context.region.min),
                                                     ToArray(c.context.region.max));
                             })
      .def_property_readonly("sensing_range_m",
                             [](const PyContext& c) { return c.context.sensing_range_m; })
      .def_property_readonly("comm_range_m",
                             [](const PyContext& c) { return c.context.comm_range_m; })
      .def_property_readonly("dt_s", [](const PyContext& c) { return c.context.dt_s; })
      .def_property_readonly("seed", [](const PyContext& c) { return c.context.seed; })
      .def_property_readonly("trial", [](const PyContext& c) { return c.context.trial; })
      .def_readonly("stream_seed", &PyContext::stream_seed,
                    "seeds this agent's own random stream (from seed, trial and id)")
      .def_readonly("arrival_radius_m", &PyContext::arrival_radius_m)
      .def_readonly("safety_distance_m", &PyContext::safety_distance_m)
      .def_readonly("station_spacing_m", &PyContext::station_spacing_m);

  py::class_<PyObservation>(m, "Observation", "What an agent senses this tick (local only).")
      .def_readonly("time_s", &PyObservation::time_s)
      .def_readonly("tick", &PyObservation::tick)
      .def_readonly("round", &PyObservation::round)
      .def_readonly("round_start", &PyObservation::round_start,
                    "the inbox is filled and a broadcast goes out this tick")
      .def_property_readonly("id", [](const PyObservation& o) { return o.self.id.value; })
      .def_property_readonly("position",
                             [](const PyObservation& o) { return ToArray(o.self.pose.position_m); })
      .def_property_readonly(
          "heading",
          [](const PyObservation& o) { return ToArray(engine::Centreline(o.self.pose)); })
      .def_property_readonly("yaw", [](const PyObservation& o) { return o.self.pose.yaw_rad; })
      .def_property_readonly("pitch", [](const PyObservation& o) { return o.self.pose.pitch_rad; })
      .def_property_readonly("speed", [](const PyObservation& o) { return o.self.speed_m_s; })
      .def_property_readonly("path_length_m",
                             [](const PyObservation& o) { return o.self.path_length_m; })
      .def_property_readonly("inbox", &InboxList,
                             "[(sender id, data)]: what neighbours broadcast last round; data is "
                             "None for a C++ agent's message")
      .def_property_readonly(
          "sightings",
          [](const PyObservation& o) {
            py::list l;
            for (const auto& t : o.sightings)
              l.append(py::make_tuple(t.id.value, ToArray(t.position_m)));
            return l;
          },
          "[(target id, position)] within R_s now")
      .def_property_readonly(
          "proximity_positions",
          [](const PyObservation& o) {
            return PointsArray(o.proximity, [](const engine::ProximitySighting& p) {
              return p.relative_position_m;
            });
          },
          "(k, 3): other vehicles within proximity range, relative to this one")
      .def_property_readonly("proximity_velocities",
                             [](const PyObservation& o) {
                               return PointsArray(o.proximity,
                                                  [](const engine::ProximitySighting& p) {
                                                    return p.relative_velocity_m_s;
                                                  });
                             })
      .def_property_readonly("proximity_radii",
                             [](const PyObservation& o) {
                               return ScalarArray<double>(
                                   o.proximity,
                                   [](const engine::ProximitySighting& p) { return p.radius_m; });
                             })
      .def_property_readonly("wall_normals",
                             [](const PyObservation& o) {
                               return PointsArray(o.walls, [](const engine::WallSighting& w) {
                                 return w.inward_normal;
                               });
                             })
      .def_property_readonly("wall_distances", [](const PyObservation& o) {
        return ScalarArray<double>(o.walls,
                                   [](const engine::WallSighting& w) { return w.distance_m; });
      });

  py::class_<PyDecision>(m, "Decision",
                         "A goal point (flown by guidance) or a command (speed, pitch rate, yaw "
                         "rate), both through collision avoidance; a broadcast at round starts.")
      .def(py::init([](const py::object& goal, const py::object& command, const py::object& at_goal,
                       bool done, py::object broadcast) {
             PyDecision d;
             if (!goal.is_none() && !command.is_none()) {
               throw py::value_error("Decision: a goal or a command, not both");
             }
             if (!goal.is_none()) d.goal = ToVec3(goal, "Decision.goal");
             if (!command.is_none()) {
               const Vec3 c = ToVec3(command, "Decision.command (speed, pitch rate, yaw rate)");
               d.command = engine::Command{c.x, c.y, c.z};
             }
             if (!at_goal.is_none()) d.at_goal = at_goal.cast<bool>();
             d.done = done;
             d.broadcast = std::move(broadcast);
             return d;
           }),
           py::kw_only(), py::arg("goal") = py::none(), py::arg("command") = py::none(),
           py::arg("at_goal") = py::none(), py::arg("done") = false,
           py::arg("broadcast") = py::none())
      .def_property_readonly("goal",
                             [](const PyDecision& d) -> py::object {
                               return d.goal ? py::object(ToArray(*d.goal)) : py::none();
                             })
      .def_readonly("done", &PyDecision::done)
      .def_readonly("broadcast", &PyDecision::broadcast);

  py::class_<PyWorld>(m, "World")
      .def(py::init<const PyScenario&, const py::object&>(), py::arg("scenario"),
           py::arg("agents") = py::none())
      .def("tick", &PyWorld::Tick, py::arg("n") = 1,
           "n ticks (fewer when the run stops); True once the run has stopped")
      .def("round", &PyWorld::Round, "ticks to the end of the round; True once stopped")
      .def("run", &PyWorld::Run, "ticks to the stop rule and returns the Result")
      .def("finish", &PyWorld::Finish, "ends the run where it is and returns its Result")
      .def(
          "snapshot", [](const PyWorld& w) { return SnapshotDict(w.run().world().snapshot()); },
          "the world now, as read-only arrays")
      .def_property_readonly("stopped", [](const PyWorld& w) { return w.run().stopped(); })
      .def_property_readonly("stop_reason", [](const PyWorld& w) { return w.run().stop_reason(); })
      .def_property_readonly("time_s", [](const PyWorld& w) { return w.run().world().time_s(); })
      .def_property_readonly("ticks", [](const PyWorld& w) { return w.run().world().tick(); })
      .def_property_readonly("rounds",
                             [](const PyWorld& w) { return w.run().world().rounds_completed(); })
      .def_property_readonly("round_ended",
                             [](const PyWorld& w) { return w.run().world().round_ended(); })
      .def_property_readonly("state_hash",
                             [](const PyWorld& w) { return w.run().world().StateHash(); })
      .def_property_readonly(
          "metrics",
          [](const PyWorld& w) { return MetricsDict(w.run().columns(), w.run().rows()); },
          "metrics.csv so far: column -> float array");
}

}  // namespace swarm3d::python
