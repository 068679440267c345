// Loads and supports (docs/model.md §7) as objects: each kind imposes its load at a level,
// says which degrees of freedom stay free, and owns the measures of the response it drives
// (axial stress and strain, compression positive, in the load's natural frame).
#pragma once

#include <memory>
#include <vector>

#include "core/body.hpp"
#include "core/case.hpp"
#include "solvers/fields.hpp"

namespace pdp {

// Whether a load compresses or pulls the specimen along y: where its peak stress lies.
enum class Sense { Compression, Tension };
// Displacement: the sign of loading.end when set (quasi-static), else of loading.rate (0
// counts as compression). Traction: the sign of sigma_y, or of sigma_x when sigma_y is 0.
Sense load_sense(const LoadingSpec& loading);

class Load {
 public:
  virtual ~Load() = default;
  // Imposes the load at `level`, in the load's natural unit (the signed displacement of the
  // top layer in m for displacement loading, the factor of the case's tractions for traction
  // loading), changing at `level_rate` per unit of time (s or pseudo step).
  virtual void apply(Fields& f, double level, double level_rate) const = 0;
  // Axial stress (Pa) and strain (-), both positive in compression; the stress as the body
  // carries the load, the strain as the load defines it at `level`.
  virtual double stress(const Fields& f) const = 0;
  virtual double strain(const Fields& f, double level) const = 0;

  // 1 for a free degree of freedom, 0 for a prescribed one or an absent point.
  const std::vector<double>& free_x() const { return free_x_; }
  const std::vector<double>& free_y() const { return free_y_; }
  Sense sense() const { return sense_; }

 protected:
  Load(const Body& body, Sense sense);
  const Body& body_;
  std::vector<double> free_x_, free_y_;
  Sense sense_;
  // The outline's extents (its bounding box): what the measures divide by.
  double width() const { return body_.outline_box[1] - body_.outline_box[0]; }
  double height() const { return body_.outline_box[3] - body_.outline_box[2]; }
};

// The load of a case's [loading] on its body (which must outlive it).
std::unique_ptr<Load> make_load(const Body& body, const LoadingSpec& loading);

}  // namespace pdp
