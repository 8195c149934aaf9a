// Decentralized 3D formation building of thesis ch. 6: consensus on heading, speed and centre
// (eq. 10), fictitious targets (eqs. 12–15), the switched speed and turn law (eqs. 19–21) with an
// optional boundary layer, rates from the turn vector (eqs. 16–18, 22–23), and the random slot
// permutation of anonymous robots (ch. 6.4, eq. 41). Also the run-level evaluator.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "controllers/agent.h"
#include "controllers/algorithm.h"
#include "controllers/avoidance.h"
#include "controllers/formation_config.h"
#include "controllers/registry.h"

namespace swarm3d::controllers {

/// What a formation agent broadcasts each round: what its neighbours' eq. 10 and eq. 41 need
/// (the vacancy test of eq. 41 uses positions only, so slot claims are not sent).
struct FormationMessage : MessagePayload {
  Vec3 position_m;  ///< ξ_j(k)
  Vec3 centre_m;    ///< ξ_j(k) + (x̃_j, ỹ_j, z̃_j)(k): its estimate of the formation centre
  double yaw_rad = 0.0;    ///< ψ̃_j(k)
  double pitch_rad = 0.0;  ///< θ̃_j(k)
  double speed_m_s = 0.0;  ///< ṽ_j(k)
};

/// Tuning of the formation law; u_max_rad_s and the speed bounds come from the profile.
struct FormationLawParams {
  double c0_m = 10.0;               ///< c_0 of eq. 12, > 2·V_max/u_max
  double boundary_layer_m = 0.0;    ///< 0 = pure switching (eqs. 20–21)
  double u_max_rad_s = 2.0;         ///< bound on |u| the law commands
  bool anonymous = false;           ///< ch. 6.4: slots chosen by eq. 41
  double lambda_m = 20.0;           ///< vacancy radius λ
  uint32_t permutation_every = 10;  ///< N: rounds between permutation updates
  bool same_initial_slot = false;   ///< anonymous: every robot starts on slot 0 (else random)
  /// a robot on a shared slot with no vacant neighbour moves to any neighbour (else it stays)
  bool escape_when_blocked = true;
};

/// eq. 20 (with a boundary layer): the speed for along-track error h − x (m, > 0 = behind).
double SwitchedSpeed(double behind_m, double consensus_speed_m_s, double v_min_m_s,
                     double v_max_m_s, double boundary_layer_m);
/// eqs. 19, 21: the turn vector u ⟂ c toward d, |u| = u_max, scaled down by λ/layer_rad while
/// the angle λ between c and d is below layer_rad (0 = pure switching).
Vec3 TurnVector(const Vec3& centreline, const Vec3& d_m, double u_max_rad_s, double layer_rad);
/// eqs. 16–18, 22–23 for the engine's model θ' = q, ψ' = r: q = ⟨u, A⟩, r = ⟨u, B⟩ / cos²θ.
void RatesFromTurn(const Vec3& u, double yaw_rad, double pitch_rad, double& pitch_rate_rad_s,
                   double& yaw_rate_rad_s);

/// One vehicle's formation controller.
class FormationAgent : public Agent {
 public:
  FormationAgent(std::shared_ptr<const FormationConfig> config, const FormationLawParams& law);

  void Reset(const AgentContext& context) override;
  Decision Step(const Observation& observation) override;

  /// The slot p(i) the agent heads for.
  uint32_t slot() const { return slot_; }
  /// Its consensus estimate of the formation centre (world, m).
  const Vec3& centre_m() const { return centre_m_; }
  double consensus_yaw_rad() const { return yaw_rad_; }
  double consensus_pitch_rad() const { return pitch_rad_; }
  double consensus_speed_m_s() const { return speed_m_s_; }
  /// Ticks on which the commanded speed jumped by more than half its range.
  uint64_t speed_switches() const { return speed_switches_; }
  /// Ticks on which the commanded turn vector jumped by more than u_max.
  uint64_t turn_switches() const { return turn_switches_; }
  /// Times the agent changed its slot (eq. 41).
  uint64_t slot_changes() const { return slot_changes_; }
  /// Where its fictitious target T_i (eqs. 12–15) was at its last step (world, m).
  const Vec3& fictitious_target_m() const { return fictitious_target_m_; }
  /// World position of slot s at time t by this agent's consensus state.
  Vec3 SlotPosition(uint32_t s, double time_s) const;

 private:
  void UpdateConsensus(const Observation& observation);
  void UpdatePermutation(const Observation& observation);

  std::shared_ptr<const FormationConfig> config_;
  FormationLawParams law_;
  AgentContext context_;
  Avoidance avoidance_;
  engine::Rng rng_;
  Vec3 centre_m_;
  Vec3 fictitious_target_m_;
  double yaw_rad_ = 0.0;
  double pitch_rad_ = 0.0;
  double speed_m_s_ = 0.0;
  uint32_t slot_ = 0;
  bool started_ = false;
  double last_speed_m_s_ = 0.0;
  Vec3 last_turn_;
  uint64_t speed_switches_ = 0;
  uint64_t turn_switches_ = 0;
  uint64_t slot_changes_ = 0;
};

/// The formation algorithm's registry entry (name "formation").
AlgorithmInfo FormationAlgorithmInfo();

}  // namespace swarm3d::controllers
