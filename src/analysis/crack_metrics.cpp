#include "analysis/crack_metrics.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pdp::analysis {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Buckets of points on a square grid of cells, for radius queries.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec2>& x, double cell) : x_(x), cell_(cell) {
    lo_ = x.empty() ? Vec2(0, 0) : x[0];
    Vec2 hi = lo_;
    for (const Vec2& p : x) lo_ = lo_.cwiseMin(p), hi = hi.cwiseMax(p);
    nx_ = int((hi.x() - lo_.x()) / cell_) + 1;
    ny_ = int((hi.y() - lo_.y()) / cell_) + 1;
    start_.assign(std::size_t(nx_) * ny_ + 1, 0);
    for (const Vec2& p : x) ++start_[key(p) + 1];
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    index_.resize(x.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int i = 0; i < int(x.size()); ++i) index_[fill[key(x[i])]++] = i;  // increasing i
  }
  // Calls f(j) for every point j within r of p (r <= cell), in increasing bucket order.
  template <class F>
  void within(const Vec2& p, double r, F f) const {
    const int cx = ix(p.x() - lo_.x()), cy = ix(p.y() - lo_.y());
    for (int by = std::max(cy - 1, 0); by <= std::min(cy + 1, ny_ - 1); ++by)
      for (int bx = std::max(cx - 1, 0); bx <= std::min(cx + 1, nx_ - 1); ++bx) {
        const std::size_t k = std::size_t(by) * nx_ + bx;
        for (int s = start_[k]; s < start_[k + 1]; ++s)
          if ((x_[index_[s]] - p).squaredNorm() <= r * r) f(index_[s]);
      }
  }

 private:
  int ix(double d) const { return int(std::floor(d / cell_)); }
  std::size_t key(const Vec2& p) const {
    return std::size_t(ix(p.y() - lo_.y())) * nx_ + ix(p.x() - lo_.x());
  }
  const std::vector<Vec2>& x_;
  double cell_;
  Vec2 lo_;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_, index_;
};

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double outline_distance(const Vec2& p, const std::vector<Vec2>& line) {
  if (line.size() == 1) return (p - line[0]).norm();
  double d = INFINITY;
  for (std::size_t k = 1; k < line.size(); ++k)
    d = std::min(d, segment_distance(p, line[k - 1], line[k]));
  return d;
}

// Mean and principal axis (unit, the larger eigenvalue's) of points, with the eigenvalues.
struct Axis {
  Vec2 mean, dir;
  double major = 0, minor = 0;
};
Axis principal_axis(const std::vector<Vec2>& pts) {
  Axis a;
  a.mean = Vec2::Zero();
  for (const Vec2& p : pts) a.mean += p;
  a.mean /= double(pts.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : pts) {
    const Vec2 d = p - a.mean;
    sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
  }
  const double n = double(pts.size());
  sxx /= n, sxy /= n, syy /= n;
  // The symmetric 2x2 eigenproblem in closed form.
  const double mid = 0.5 * (sxx + syy), rad = std::hypot(0.5 * (sxx - syy), sxy);
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  a.dir = Vec2(std::cos(theta), std::sin(theta));
  a.major = mid + rad;
  a.minor = mid - rad;
  return a;
}

// Angle of a direction in [0, 180) degrees (an undirected line).
double line_angle(const Vec2& d) {
  double a = std::atan2(d.y(), d.x()) * kDeg;
  if (a < 0) a += 180.0;
  if (a >= 180.0) a -= 180.0;
  return a;
}
double angle_between(const Vec2& a, const Vec2& b) {  // 0..180 degrees
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * kDeg;
}

// Where p lies relative to the flaws: at a tip, on a flaw, or in the body.
struct Place {
  Site site = Site::Body;
  std::optional<int> flaw, tip;
  double distance = INFINITY;
};
Place place_of(const Vec2& p, const Input& in, const Rules& r) {
  Place best;
  for (int f = 0; f < int(in.flaws.size()); ++f)
    for (int t = 0; t < 2; ++t) {
      const double d = (p - in.flaws[f].tips[t]).norm();
      if (d <= r.tip_radius * in.horizon && d < best.distance) best = {Site::Tip, f, t, d};
    }
  if (best.site == Site::Tip) return best;
  for (int f = 0; f < int(in.flaws.size()); ++f) {
    const double d = outline_distance(p, in.flaws[f].outline);
    if (d <= r.flaw_radius * in.horizon && d < best.distance) best = {Site::Flaw, f, {}, d};
  }
  return best;
}

// Specimen points that can hold a crack: not in the layers, nor within layer_margin of them or
// of a loaded edge.
std::vector<char> eligible_points(const Input& in, const Rules& r) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < in.x.size(); ++i)
    if (in.region.empty() || in.region[i] == 1)
      lo = std::min(lo, in.x[i].y()), hi = std::max(hi, in.x[i].y());
  const bool layers = std::any_of(in.region.begin(), in.region.end(), [](int g) { return g != 1; });
  const double margin = layers ? r.layer_margin * in.horizon : 0.0;
  std::vector<char> ok(in.x.size());
  for (std::size_t i = 0; i < in.x.size(); ++i)
    ok[i] = (in.region.empty() || in.region[i] == 1) && in.x[i].y() > lo + margin &&
            in.x[i].y() < hi - margin;
  // The loaded row sits half a cell inside the outline, and a point a horizon from that row
  // still holds a bond to it: a horizon plus a cell from the outline.
  const double edge_margin = r.layer_margin * in.horizon + in.dx;
  for (std::size_t i = 0; i < in.x.size(); ++i)
    for (const auto& e : in.loaded_edges)
      if (ok[i] && segment_distance(in.x[i], e[0], e[1]) < edge_margin) ok[i] = 0;
  return ok;
}

// Points of a frame that are cracked: eligible, not the flaw itself, damage gained >= threshold.
std::vector<char> cracked_points(const Input& in, const Rules& r, const std::vector<char>& ok,
                                 const std::vector<double>& damage) {
  const std::vector<double>& ref = in.frames.front().damage;
  std::vector<char> c(in.x.size(), 0);
  for (std::size_t i = 0; i < in.x.size(); ++i) {
    if (!ok[i] || damage[i] - ref[i] < r.threshold) continue;
    bool core = false;
    for (const Flaw& f : in.flaws)
      core |= outline_distance(in.x[i], f.outline) < r.flaw_core * in.dx;
    c[i] = !core;
  }
  return c;
}

// The vertices of a crack: one every half horizon along its points' principal axis, each the
// mean of the points weighted by a triangle of half-width one horizon in the axial coordinate.
// The window spans several lattice rows, so a slightly tilted axis does not alias the rows into
// a zigzag.
std::vector<Vec2> trace(const std::vector<Vec2>& pts, const Axis& a, double horizon) {
  double tmin = INFINITY, tmax = -INFINITY;
  std::vector<double> t(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    t[i] = (pts[i] - a.mean).dot(a.dir);
    tmin = std::min(tmin, t[i]), tmax = std::max(tmax, t[i]);
  }
  const int n = std::max(int(std::ceil((tmax - tmin) / (0.5 * horizon))), 1) + 1;
  std::vector<Vec2> line;
  for (int k = 0; k < n; ++k) {
    const double tk = tmin + (tmax - tmin) * k / (n - 1);
    Vec2 sum = Vec2::Zero();
    double w = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double wi = std::max(0.0, 1.0 - std::abs(t[i] - tk) / horizon);
      sum += wi * pts[i], w += wi;
    }
    if (w > 0) line.push_back(sum / w);
  }
  return line;
}

double polyline_length(const std::vector<Vec2>& l) {
  double s = 0;
  for (std::size_t k = 1; k < l.size(); ++k) s += (l[k] - l[k - 1]).norm();
  return s;
}

CrackType classify(const Crack& c, const Input& in, const Rules& r, const Axis& axis) {
  if (c.origin == Site::Body) {
    if (!in.flaws.empty()) return CrackType::None;
    const double from_load = angle_between(axis.dir, Vec2(0, 1));
    const double a = std::min(from_load, 180.0 - from_load);
    return a >= 15.0 && a <= 75.0 ? CrackType::ShearBand : CrackType::None;
  }
  if (c.origin != Site::Tip) return CrackType::None;
  const Flaw& f = in.flaws[*c.flaw];
  const Vec2 tip = f.tips[*c.tip], other = f.tips[1 - *c.tip];
  const Vec2 d0(std::cos(c.direction_deg / kDeg), std::sin(c.direction_deg / kDeg));
  if (angle_between(d0, tip - other) <= r.coplanar_deg) return CrackType::CoplanarSecondary;
  const Vec2 overall = c.polyline.back() - c.polyline.front();
  const double from_load = angle_between(overall, Vec2(0, 1));
  if (std::min(from_load, 180.0 - from_load) <= r.axial_deg) {
    // A wing grows away from the flaw on its tip's side (upper tip upward), an anti-wing back.
    const bool same_side = (overall.y() > 0) == (tip.y() > other.y());
    return same_side ? CrackType::Wing : CrackType::AntiWing;
  }
  return CrackType::ObliqueSecondary;
}

std::vector<Crack> cracks_of(const Input& in, const Rules& r, const PointGrid& grid,
                             const std::vector<char>& cracked) {
  const int n = int(in.x.size());
  std::vector<int> comp(n, -1);
  std::vector<Crack> out;
  const double link = 1.5 * in.dx;  // 8-neighbours on the lattice
  for (int seed = 0; seed < n; ++seed) {
    if (!cracked[seed] || comp[seed] >= 0) continue;
    std::vector<int> members{seed}, stack{seed};
    comp[seed] = seed;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      grid.within(in.x[i], link, [&](int j) {
        if (cracked[j] && comp[j] < 0) comp[j] = seed, members.push_back(j), stack.push_back(j);
      });
    }
    std::vector<Vec2> pts;
    for (int i : members) pts.push_back(in.x[i]);
    if (pts.size() < 3) continue;
    const Axis axis = principal_axis(pts);
    Crack c;
    c.points = int(pts.size());
    c.polyline = trace(pts, axis, in.horizon);
    c.length = polyline_length(c.polyline);
    if (c.length < r.min_length * in.horizon) continue;
    // The origin: the tip (or else flaw) nearest any of its points.
    Place origin;
    Vec2 from = pts[0];  // the point of the crack at its origin
    for (const Vec2& p : pts) {
      const Place q = place_of(p, in, r);
      if (int(q.site) < int(origin.site) || (q.site == origin.site && q.distance < origin.distance))
        origin = q, from = p;
    }
    for (int f = 0; f < int(in.flaws.size()); ++f)
      for (const Vec2& p : pts)
        if (outline_distance(p, in.flaws[f].outline) <= r.flaw_radius * in.horizon) {
          c.flaws_touched.push_back(f);
          break;
        }
    c.origin = origin.site, c.flaw = origin.flaw, c.tip = origin.tip;
    if (origin.site == Site::Tip) from = in.flaws[*origin.flaw].tips[*origin.tip];
    if (origin.site != Site::Body &&  // run the polyline outward from the origin
        (c.polyline.back() - from).norm() < (c.polyline.front() - from).norm())
      std::reverse(c.polyline.begin(), c.polyline.end());
    // Initial direction: the chord over the first two horizons (or half the crack).
    const double reach = std::min(2.0 * in.horizon, 0.5 * c.length);
    Vec2 end = c.polyline.back();
    for (const Vec2& v : c.polyline)
      if ((v - c.polyline.front()).norm() >= reach) {
        end = v;
        break;
      }
    const Vec2 d = end - c.polyline.front();
    c.direction_deg =
        origin.site == Site::Body ? line_angle(axis.dir) : std::atan2(d.y(), d.x()) * kDeg;
    double turn = 0;
    for (std::size_t k = 2; k < c.polyline.size(); ++k)
      turn +=
          angle_between(c.polyline[k - 1] - c.polyline[k - 2], c.polyline[k] - c.polyline[k - 1]) /
          kDeg;
    c.mean_curvature = c.length > 0 ? turn / c.length : 0.0;
    c.type = classify(c, in, r, axis);
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Crack& a, const Crack& b) { return a.length > b.length; });
  return out;
}

// Band directions: each cracked point's local line direction (principal axis of the cracked
// points within two horizons, kept where it is clearly a line and 15 to 75 degrees from the
// load axis), histogrammed over [0, 180) in
// 1-degree bins smoothed over +-5 degrees; the highest peak, and the highest one at least
// band_separation_deg from it with at least a quarter of its weight.
std::vector<double> band_angles(const Input& in, const Rules& r, const std::vector<char>& cracked) {
  std::vector<double> hist(180, 0.0);
  const double rad = 2.0 * in.horizon;
  const PointGrid wide(in.x, rad);
  for (int i = 0; i < int(in.x.size()); ++i) {
    if (!cracked[i]) continue;
    std::vector<Vec2> near;
    wide.within(in.x[i], rad, [&](int j) {
      if (cracked[j]) near.push_back(in.x[j]);
    });
    if (near.size() < 5) continue;
    const Axis a = principal_axis(near);
    if (a.major < 9.0 * a.minor) continue;  // not line-like (a crossing, a blob)
    const double angle = line_angle(a.dir), from_load = std::abs(angle - 90.0);
    // A shear band is inclined: axial splitting and edge damage (near the load axis) and
    // crushing parallel to the platens are not bands.
    if (from_load < 15.0 || from_load > 75.0) continue;
    hist[std::min(int(angle), 179)] += 1.0;
  }
  std::vector<double> smooth(180, 0.0);
  for (int b = 0; b < 180; ++b)
    for (int k = -5; k <= 5; ++k) smooth[b] += hist[(b + k + 180) % 180];
  const auto circ = [](int a, int b) {
    const int d = std::abs(a - b) % 180;
    return std::min(d, 180 - d);
  };
  const int p1 = int(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
  if (smooth[p1] <= 0) return {};
  int p2 = -1;
  for (int b = 0; b < 180; ++b)
    if (circ(b, p1) >= r.band_separation_deg && (p2 < 0 || smooth[b] > smooth[p2])) p2 = b;
  // The weighted mean angle of the peak's window, for sub-degree resolution.
  const auto refine = [&](int p) {
    double s = 0, w = 0;
    for (int k = -5; k <= 5; ++k)
      s += hist[(p + k + 180) % 180] * (p + k), w += hist[(p + k + 180) % 180];
    double a = s / w;
    return a < 0 ? a + 180 : a >= 180 ? a - 180 : a;
  };
  std::vector<double> out{refine(p1)};
  if (p2 >= 0 && smooth[p2] >= 0.25 * smooth[p1]) out.push_back(refine(p2));
  return out;
}

}  // namespace

Flaw make_flaw(std::vector<Vec2> outline) {
  if (outline.empty()) throw std::invalid_argument("a flaw outline needs a point");
  Flaw f;
  const bool closed = outline.size() > 2 && (outline.front() - outline.back()).norm() == 0.0;
  if (!closed) {
    f.tips[0] = outline.front(), f.tips[1] = outline.back();
  } else {
    const Axis a = principal_axis(outline);
    auto lo = outline.begin(), hi = outline.begin();
    for (auto it = outline.begin(); it != outline.end(); ++it) {
      if ((*it - a.mean).dot(a.dir) < (*lo - a.mean).dot(a.dir)) lo = it;
      if ((*it - a.mean).dot(a.dir) > (*hi - a.mean).dot(a.dir)) hi = it;
    }
    f.tips[0] = *lo, f.tips[1] = *hi;
  }
  f.outline = std::move(outline);
  return f;
}

const char* to_string(Site s) {
  switch (s) {
    case Site::Tip:
      return "tip";
    case Site::Flaw:
      return "flaw";
    case Site::Body:
      return "body";
  }
  return "body";
}

const char* to_string(CrackType t) {
  switch (t) {
    case CrackType::None:
      return "none";
    case CrackType::Wing:
      return "wing";
    case CrackType::AntiWing:
      return "anti_wing";
    case CrackType::CoplanarSecondary:
      return "coplanar_secondary";
    case CrackType::ObliqueSecondary:
      return "oblique_secondary";
    case CrackType::ShearBand:
      return "shear_band";
  }
  return "none";
}

Metrics compute_metrics(const Input& in, const Rules& r) {
  if (in.frames.empty()) throw std::invalid_argument("crack metrics need at least one frame");
  for (const FrameDamage& f : in.frames)
    if (f.damage.size() != in.x.size())
      throw std::invalid_argument("a frame's damage does not match the points");
  Metrics m;
  m.rules = r;
  m.first_break_step = in.first_break_step;
  const PointGrid grid(in.x, 1.5 * in.dx);
  const std::vector<char> ok = eligible_points(in, r);
  if (in.frames.size() > 1) {
    m.frame_interval = in.frames[1].step - in.frames[0].step;
    for (std::size_t k = 2; k < in.frames.size(); ++k)
      m.frame_interval = std::max(m.frame_interval, in.frames[k].step - in.frames[k - 1].step);
  }
  const auto fraction = [&](double s) {
    return in.peak_stress_MPa != 0 ? std::abs(s) / std::abs(in.peak_stress_MPa) : 0.0;
  };
  // Initiation: the first frame in which an eligible point gained damage (a bond broke); the
  // point that gained most, the lowest index among equals.
  const std::vector<double>& ref = in.frames.front().damage;
  for (std::size_t k = 1; k < in.frames.size() && !m.initiation; ++k) {
    const FrameDamage& f = in.frames[k];
    int best = -1;
    for (int i = 0; i < int(in.x.size()); ++i)
      if (ok[i] && f.damage[i] > ref[i] + 1e-12 &&
          (best < 0 || f.damage[i] - ref[i] > f.damage[best] - ref[best]))
        best = i;
    if (best < 0) continue;
    const Place p = place_of(in.x[best], in, r);
    m.initiation =
        Initiation{f.step, f.stress_MPa, fraction(f.stress_MPa), in.x[best], p.site, p.flaw};
  }
  // Coalescence: the first frame with a crack touching both flaws of a pair.
  for (std::size_t k = 0; k < in.frames.size(); ++k) {
    const FrameDamage& f = in.frames[k];
    for (const Crack& c : cracks_of(in, r, grid, cracked_points(in, r, ok, f.damage)))
      for (std::size_t a = 0; a < c.flaws_touched.size(); ++a)
        for (std::size_t b = a + 1; b < c.flaws_touched.size(); ++b) {
          const int i = c.flaws_touched[a], j = c.flaws_touched[b];
          const bool known =
              std::any_of(m.coalescences.begin(), m.coalescences.end(),
                          [&](const Coalescence& q) { return q.flaw_i == i && q.flaw_j == j; });
          if (!known) m.coalescences.push_back({i, j, f.step, f.stress_MPa, c.type});
        }
  }
  const std::vector<char> last = cracked_points(in, r, ok, in.frames.back().damage);
  m.cracks = cracks_of(in, r, grid, last);
  // The joining crack's type is the one it has in the last frame.
  for (Coalescence& q : m.coalescences)
    for (const Crack& c : m.cracks)
      if (std::count(c.flaws_touched.begin(), c.flaws_touched.end(), q.flaw_i) &&
          std::count(c.flaws_touched.begin(), c.flaws_touched.end(), q.flaw_j)) {
        q.type = c.type;
        break;
      }
  if (in.flaws.empty()) m.band_angles_deg = band_angles(in, r, last);
  return m;
}

std::string to_json(const Metrics& m) {
  using nlohmann::json;
  const auto opt = [](const std::optional<int>& v) { return v ? json(*v) : json(nullptr); };
  json j;
  j["rules"] = {{"damage_threshold", m.rules.threshold},
                {"tip_radius_horizons", m.rules.tip_radius},
                {"flaw_radius_horizons", m.rules.flaw_radius},
                {"layer_margin_horizons", m.rules.layer_margin},
                {"min_length_horizons", m.rules.min_length},
                {"doc", "docs/crack-metrics.md"}};
  j["frame_interval_steps"] = m.frame_interval;
  j["first_break_step"] = opt(m.first_break_step);
  if (m.initiation) {
    const Initiation& i = *m.initiation;
    j["initiation"] = {{"step", i.step},
                       {"stress_MPa", i.stress_MPa},
                       {"fraction_of_peak", i.fraction_of_peak},
                       {"x", i.at.x()},
                       {"y", i.at.y()},
                       {"site", to_string(i.site)},
                       {"flaw", opt(i.flaw)}};
  } else {
    j["initiation"] = nullptr;
  }
  j["cracks"] = json::array();
  for (const Crack& c : m.cracks) {
    json line = json::array();
    for (const Vec2& v : c.polyline) line.push_back({v.x(), v.y()});
    j["cracks"].push_back(
        {{"polyline", line},
         {"origin", to_string(c.origin)},
         {"flaw", opt(c.flaw)},
         {"tip", opt(c.tip)},
         {"direction_deg", c.direction_deg},
         {"mean_curvature_per_m", c.mean_curvature},
         {"length_m", c.length},
         {"points", c.points},
         {"type", c.type == CrackType::None ? json(nullptr) : json(to_string(c.type))},
         {"flaws_touched", c.flaws_touched}});
  }
  j["coalescence"] = json::array();
  for (const Coalescence& q : m.coalescences)
    j["coalescence"].push_back(
        {{"flaws", {q.flaw_i, q.flaw_j}},
         {"step", q.step},
         {"stress_MPa", q.stress_MPa},
         {"type", q.type == CrackType::None ? json(nullptr) : json(to_string(q.type))}});
  j["bands"] = {{"angles_deg", m.band_angles_deg}};
  return j.dump(2) + "\n";
}

namespace {

Site site_named(const std::string& name) {
  for (Site s : {Site::Tip, Site::Flaw, Site::Body})
    if (name == to_string(s)) return s;
  throw std::runtime_error("metrics.json: unknown site '" + name + "'");
}

CrackType type_of(const nlohmann::json& j) {
  if (j.is_null()) return CrackType::None;
  for (CrackType t : {CrackType::Wing, CrackType::AntiWing, CrackType::CoplanarSecondary,
                      CrackType::ObliqueSecondary, CrackType::ShearBand})
    if (j.get<std::string>() == to_string(t)) return t;
  throw std::runtime_error("metrics.json: unknown crack type '" + j.get<std::string>() + "'");
}

std::optional<int> optional_int(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : std::optional<int>(j.get<int>());
}

}  // namespace

Metrics metrics_from_json(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    Metrics m;
    const auto& r = j.at("rules");
    m.rules.threshold = r.at("damage_threshold");
    m.rules.tip_radius = r.at("tip_radius_horizons");
    m.rules.flaw_radius = r.at("flaw_radius_horizons");
    m.rules.layer_margin = r.at("layer_margin_horizons");
    m.rules.min_length = r.at("min_length_horizons");
    m.frame_interval = j.at("frame_interval_steps");
    m.first_break_step = optional_int(j.at("first_break_step"));
    if (const auto& i = j.at("initiation"); !i.is_null()) {
      Initiation a;
      a.step = i.at("step");
      a.stress_MPa = i.at("stress_MPa");
      a.fraction_of_peak = i.at("fraction_of_peak");
      a.at = Vec2(i.at("x").get<double>(), i.at("y").get<double>());
      a.site = site_named(i.at("site"));
      a.flaw = optional_int(i.at("flaw"));
      m.initiation = a;
    }
    for (const auto& c : j.at("cracks")) {
      Crack k;
      for (const auto& v : c.at("polyline"))
        k.polyline.emplace_back(v.at(0).get<double>(), v.at(1).get<double>());
      k.origin = site_named(c.at("origin"));
      k.flaw = optional_int(c.at("flaw"));
      k.tip = optional_int(c.at("tip"));
      k.direction_deg = c.at("direction_deg");
      k.mean_curvature = c.at("mean_curvature_per_m");
      k.length = c.at("length_m");
      k.points = c.at("points");
      k.type = type_of(c.at("type"));
      k.flaws_touched = c.at("flaws_touched").get<std::vector<int>>();
      m.cracks.push_back(std::move(k));
    }
    for (const auto& q : j.at("coalescence"))
      m.coalescences.push_back({q.at("flaws").at(0), q.at("flaws").at(1), q.at("step"),
                                q.at("stress_MPa"), type_of(q.at("type"))});
    m.band_angles_deg = j.at("bands").at("angles_deg").get<std::vector<double>>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("metrics.json: ") + e.what());
  }
}

}  // namespace pdp::analysis
