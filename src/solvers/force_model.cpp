#include "solvers/force_model.hpp"

#include <istream>
#include <ostream>

#include "core/comm.hpp"
#include "materials/pmb.hpp"
#include "materials/rock.hpp"
#include "solvers/force_loop.hpp"

namespace pdp {

namespace {

template <BondLaw Law>
class BondForces final : public ForceModel {
 public:
  BondForces(Law law, Body& body) : law_(law), body_(body) {
    if constexpr (Law::kHasHistory)
      hist_ = zeroed_history<typename Law::History>(body.bond_slots());
  }
  // On a strip the halo's displacements are fetched first and the break counts summed over
  // the strips (core/comm.hpp); on one rank both are nothing.
  std::int64_t compute(Fields& f) override {
    comm::exchange_halo(body_, f.ux, f.uy);
    return comm::sum(body_.strip, internal_forces(body_, law_, hist_, f, &fresh_));
  }
  std::int64_t trial(Fields& f) override {
    comm::exchange_halo(body_, f.ux, f.uy);
    return comm::sum(body_.strip, internal_forces<false>(body_, law_, hist_, f, &fresh_));
  }
  void tangent(const Fields& f, BondStiffness& k) const override {
    tangent_stiffness(body_, law_, hist_, f, k);
  }
  PointObservables observe(const Fields& f, bool damage, bool bond_damage,
                           bool energy) const override {
    return point_observables(body_, law_, hist_, f, damage, bond_damage, energy);
  }
  void write_history(std::ostream& out) const override {
    out.write(reinterpret_cast<const char*>(hist_.data()),
              std::streamsize(hist_.size() * sizeof(typename Law::History)));
  }
  void read_history(std::istream& in) override {
    in.read(reinterpret_cast<char*>(hist_.data()),
            std::streamsize(hist_.size() * sizeof(typename Law::History)));
    fresh_.forget();
  }

 private:
  Law law_;
  Body& body_;
  HistoryArray<typename Law::History> hist_;
  FreshChunks fresh_;  // what the force loop knows of hist_
};

template <class Law>
std::unique_ptr<ForceModel> make(const MaterialSpec& material, Body& body) {
  return std::make_unique<BondForces<Law>>(Law(material), body);
}

}  // namespace

std::unique_ptr<ForceModel> make_force_model(const MaterialSpec& material, Body& body) {
  if (material.model == MaterialModel::Rock) {
    if (material.history == History::Elastic)
      return std::make_unique<BondForces<RockElasticLaw>>(RockElasticLaw(material), body);
    switch (material.history_precision) {
      case HistoryPrecision::Q16:
        return make<RockIrreversibleLaw<HistoryPrecision::Q16>>(material, body);
      case HistoryPrecision::Fp32:
        return make<RockIrreversibleLaw<HistoryPrecision::Fp32>>(material, body);
      case HistoryPrecision::Fp64:
        break;
    }
    return make<RockIrreversibleLaw<HistoryPrecision::Fp64>>(material, body);
  }
  return std::make_unique<BondForces<PmbLaw>>(PmbLaw{material.s0}, body);
}

}  // namespace pdp
