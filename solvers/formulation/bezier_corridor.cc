#include "solvers/formulation/bezier_corridor.h"

#include "core/polynomial_trajectory.h"
#include "solvers/formulation/limit_polygon.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace trajlab {

bool BezierCorridorOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  std::ostringstream os;
  if (derivative_order < 1) return fail("derivative_order (k) must be >= 1");
  if (degree < 2 * derivative_order - 1) {
    os << "degree (n) = " << degree << " is below 2k-1 = " << 2 * derivative_order - 1;
    return fail(os.str());
  }
  if (degree > 40) return fail("degree (n) above 40 is not supported");
  if (continuity_order < 0 || continuity_order > degree - 1) {
    os << "continuity_order = " << continuity_order << " must lie in 0..n-1 = 0.."
       << degree - 1;
    return fail(os.str());
  }
  if (boundary_order < 0 || boundary_order > degree - 1) {
    os << "boundary_order = " << boundary_order << " must lie in 0..n-1 = 0.." << degree - 1;
    return fail(os.str());
  }
  if (!std::isfinite(margin) || margin < 0.0) return fail("margin must be finite and >= 0 m");
  if (limit_jerk && degree < 3) return fail("limit_jerk needs degree >= 3");
  return true;
}

Eigen::MatrixXd BezierCorridorInput::StartDerivatives() const {
  if (start_derivatives.size() != 0) return start_derivatives;
  return Eigen::MatrixXd::Zero(dimension(), options.boundary_order);
}

Eigen::MatrixXd BezierCorridorInput::EndDerivatives() const {
  if (end_derivatives.size() != 0) return end_derivatives;
  return Eigen::MatrixXd::Zero(dimension(), options.boundary_order);
}

bool BezierCorridorInput::IsValid(std::string* why) const {
  auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  std::string reason;
  if (!options.IsValid(&reason)) return fail("options: " + reason);
  std::ostringstream os;
  const int D = dimension();
  const int h = num_segments();
  if (D < 1) return fail("start is empty (need a D >= 1 point)");
  if (goal.size() != D) {
    os << "goal has " << goal.size() << " coordinates, start has " << D;
    return fail(os.str());
  }
  if (!start.allFinite() || !goal.allFinite()) return fail("start or goal is not finite");
  if (h < 1) return fail("need at least one segment duration");
  if (static_cast<int>(boxes.size()) != h) {
    os << boxes.size() << " boxes but " << h << " durations (one box per segment)";
    return fail(os.str());
  }
  for (int j = 0; j < h; ++j) {
    if (!std::isfinite(durations[j]) || !(durations[j] > 0.0)) {
      os << "duration " << j << " is " << durations[j] << " (must be finite and > 0)";
      return fail(os.str());
    }
    const AxisAlignedBox& box = boxes[j];
    if (box.min.size() != D || box.max.size() != D) {
      os << "box " << j << " is not " << D << "-dimensional";
      return fail(os.str());
    }
    if (!box.min.allFinite() || !box.max.allFinite() || (box.max - box.min).minCoeff() < 0.0) {
      os << "box " << j << " is not finite or has min > max";
      return fail(os.str());
    }
  }
  const int b = options.boundary_order;
  for (const auto* boundary : {&start_derivatives, &end_derivatives}) {
    const char* name = boundary == &start_derivatives ? "start" : "end";
    if (boundary->size() == 0) continue;
    if (boundary->rows() != D || boundary->cols() != b) {
      os << name << "_derivatives is " << boundary->rows() << "x" << boundary->cols()
         << "; expected " << D << "x" << b << " (derivatives 1..boundary_order) or empty";
      return fail(os.str());
    }
    if (!boundary->allFinite()) {
      os << name << "_derivatives has a non-finite entry";
      return fail(os.str());
    }
  }
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (options.limit_velocity && !positive(limits.v_max)) {
    return fail("limit_velocity needs a finite limits.v_max > 0");
  }
  if (options.limit_acceleration && !positive(limits.a_max)) {
    return fail("limit_acceleration needs a finite limits.a_max > 0");
  }
  if (options.limit_jerk && !positive(limits.j_max)) {
    return fail("limit_jerk needs a finite limits.j_max > 0");
  }
  if (limits.euclidean()) {
    if (D != 2) {
      os << "Euclidean limits (limits.norm = euclidean) need a 2-D problem, this one is " << D
         << "-D (use per-axis limits)";
      return fail(os.str());
    }
    if (limits.polygon_sides < KinematicLimits::kMinPolygonSides ||
        limits.polygon_sides > KinematicLimits::kMaxPolygonSides) {
      os << "limits.polygon_sides = " << limits.polygon_sides << " must lie in "
         << KinematicLimits::kMinPolygonSides << ".." << KinematicLimits::kMaxPolygonSides;
      return fail(os.str());
    }
  }
  return true;
}

namespace {

using Triplet = Eigen::Triplet<double, int>;

// Appends rows of the constraint matrix together with their bounds and labels. A row is
// written on control points; each point's terms (its free variables) go into the row, and
// its constant part r + δ moves the row's bounds. Duplicate columns are summed and
// coefficients that cancel (to rounding) are dropped; a row left without a variable is not
// emitted but checked against its bounds.
class RowWriter {
 public:
  RowWriter(const BezierCorridorFormulation& formulation, std::vector<Triplet>* entries,
            std::vector<double>* lower, std::vector<double>* upper,
            std::vector<RowLabel>* labels)
      : formulation_(formulation), entries_(entries), lower_(lower), upper_(upper),
        labels_(labels) {}

  void Begin(double lower, double upper, const RowLabel& label) {
    lower_bound_ = lower;
    upper_bound_ = upper;
    label_ = label;
    offset_ = 0.0;
    terms_.clear();
  }

  // weight · Δ^r c_{first} of (segment, axis): Σ_l weight (−1)^(r−l) C(r, l) c_{first+l}.
  void AddDifference(int segment, int axis, int first, int order, double weight) {
    const int D = formulation_.dimension();
    const int n = formulation_.degree();
    for (int l = 0; l <= order; ++l) {
      const double sign = (order - l) % 2 == 0 ? 1.0 : -1.0;
      const int point = BezierCorridorFormulation::PointIndex(D, n, segment, axis, first + l);
      formulation_.AddPointTerms(point, weight * sign * Binomial(order, l), &terms_, &offset_);
    }
    offset_ += weight * formulation_.ReferenceDifference(segment, axis, first, order);
  }

  // Emits the row; returns false (row dropped) when it has no variable left and its constant
  // value lies outside the bounds by more than rounding.
  bool End() {
    std::sort(terms_.begin(), terms_.end(),
              [](const auto& a, const auto& b) { return a.column < b.column; });
    std::size_t kept = 0;
    double largest = 0.0;
    for (std::size_t t = 0; t < terms_.size(); ++t) {
      if (kept > 0 && terms_[kept - 1].column == terms_[t].column) {
        terms_[kept - 1].coefficient += terms_[t].coefficient;
      } else {
        terms_[kept++] = terms_[t];
      }
    }
    terms_.resize(kept);
    for (const auto& t : terms_) largest = std::max(largest, std::abs(t.coefficient));
    const double lower = lower_bound_ - offset_;
    const double upper = upper_bound_ - offset_;
    bool any = false;
    for (const auto& t : terms_) any |= std::abs(t.coefficient) > kCancelled * largest;
    if (!any) {
      const double slack = 1e-12 * (1.0 + std::abs(offset_));
      return lower <= slack && upper >= -slack;
    }
    const int row = static_cast<int>(lower_->size());
    lower_->push_back(lower);
    upper_->push_back(upper);
    labels_->push_back(label_);
    for (const auto& t : terms_) {
      if (std::abs(t.coefficient) > kCancelled * largest) {
        entries_->emplace_back(row, t.column, t.coefficient);
      }
    }
    return true;
  }

  const RowLabel& label() const { return label_; }

 private:
  // A sum of O(1) coefficients that should be zero ends within a few ulps of it.
  static constexpr double kCancelled = 1e-12;

  const BezierCorridorFormulation& formulation_;
  std::vector<Triplet>* entries_;
  std::vector<double>* lower_;
  std::vector<double>* upper_;
  std::vector<RowLabel>* labels_;
  std::vector<BezierCorridorFormulation::Term> terms_;
  double lower_bound_ = 0.0;
  double upper_bound_ = 0.0;
  double offset_ = 0.0;
  RowLabel label_;
};

RowLabel::Kind HodographKind(int order) {
  return order == 1   ? RowLabel::Kind::kVelocity
         : order == 2 ? RowLabel::Kind::kAcceleration
                      : RowLabel::Kind::kJerk;
}

std::string DescribePoint(const Eigen::VectorXd& p) {
  std::ostringstream os;
  os << "(";
  for (Eigen::Index d = 0; d < p.size(); ++d) os << (d ? ", " : "") << p[d];
  os << ")";
  return os.str();
}

}  // namespace

Eigen::MatrixXd BernsteinEnergyHessian(int degree, int order, double duration) {
  const int n = degree;
  const int k = order;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n + 1, n + 1);
  if (k > n) return H;
  const int m = n - k;
  // Δ_k (rows: control points of the k-th hodograph in units of n!/(n−k)!).
  Eigen::MatrixXd diff = Eigen::MatrixXd::Zero(m + 1, n + 1);
  for (int i = 0; i <= m; ++i) {
    for (int l = 0; l <= k; ++l) diff(i, i + l) = ((k - l) % 2 == 0 ? 1.0 : -1.0) * Binomial(k, l);
  }
  // Gram matrix of the degree-m Bernstein basis on [0, 1].
  Eigen::MatrixXd gram(m + 1, m + 1);
  for (int i = 0; i <= m; ++i) {
    for (int l = 0; l <= m; ++l) {
      gram(i, l) = Binomial(m, i) * Binomial(m, l) / ((2 * m + 1) * Binomial(2 * m, i + l));
    }
  }
  const double falling = FallingFactorial(n, k);
  // dt = T dτ and d/dt = T⁻¹ d/dτ: the integral scales by T^(1−2k).
  const double scale = falling * falling * std::pow(duration, 1 - 2 * k);
  H.noalias() = scale * (diff.transpose() * gram * diff);
  return H;
}

Status BezierCorridorFormulation::Build(const BezierCorridorInput& input, QpProblem* problem,
                                        std::string* message) {
  auto report = [message](Status status, const std::string& text) {
    if (message) *message = text;
    return status;
  };
  std::string why;
  if (!input.IsValid(&why)) return report(Status::kInvalidInput, "bezier_corridor input: " + why);
  const BezierCorridorOptions& opt = input.options;
  const int D = input.dimension();
  const int h = input.num_segments();
  const int n = opt.degree;
  const int k = opt.derivative_order;
  const int c = opt.continuity_order;
  const int b = opt.boundary_order;
  const Eigen::MatrixXd start_derivatives = input.StartDerivatives();
  const Eigen::MatrixXd end_derivatives = input.EndDerivatives();

  // Geometric impossibilities, reported before any solve (see the header).
  std::vector<AxisAlignedBox> boxes(input.boxes);
  for (int j = 0; j < h; ++j) {
    boxes[j].min.array() += opt.margin;
    boxes[j].max.array() -= opt.margin;
    if ((boxes[j].max - boxes[j].min).minCoeff() < 0.0) {
      std::ostringstream os;
      os << "box " << j << " has no room left after the margin of " << opt.margin << " m";
      return report(Status::kInfeasible, os.str());
    }
  }
  if (!boxes.front().Contains(input.start)) {
    return report(Status::kInfeasible, "the start " + DescribePoint(input.start) +
                                           " lies outside box 0 (after the margin)");
  }
  if (!boxes.back().Contains(input.goal)) {
    std::ostringstream os;
    os << "the goal " << DescribePoint(input.goal) << " lies outside box " << h - 1
       << " (after the margin)";
    return report(Status::kInfeasible, os.str());
  }
  for (int j = 0; j + 1 < h; ++j) {
    const Eigen::VectorXd lo = boxes[j].min.cwiseMax(boxes[j + 1].min);
    const Eigen::VectorXd hi = boxes[j].max.cwiseMin(boxes[j + 1].max);
    if ((hi - lo).minCoeff() < 0.0) {
      std::ostringstream os;
      os << "boxes " << j << " and " << j + 1 << " do not intersect (after the margin): "
         << "the joint position cannot lie in both";
      return report(Status::kInfeasible, os.str());
    }
  }
  // The first (last) hodograph control point IS the boundary derivative: it must meet the
  // rows of eq. 8 whatever the durations (per axis: |g_d| ≤ limit; Euclidean: g in the
  // limit polygon, which needs ‖g‖ ≤ limit and, away from the vertices, a little less).
  const double hodograph_limit[3] = {opt.limit_velocity ? input.limits.v_max : INFINITY,
                                     opt.limit_acceleration ? input.limits.a_max : INFINITY,
                                     opt.limit_jerk ? input.limits.j_max : INFINITY};
  const bool euclidean = input.limits.euclidean();
  const int sides = input.limits.polygon_sides;
  for (int r = 1; r <= std::min(b, 3); ++r) {
    for (const Eigen::MatrixXd* state : {&start_derivatives, &end_derivatives}) {
      const char* end = state == &start_derivatives ? "start" : "end";
      if (euclidean) {
        const Eigen::Vector2d g = state->col(r - 1);
        if (std::isfinite(hodograph_limit[r - 1]) &&
            LimitPolygonRatio(sides, hodograph_limit[r - 1], g) > 1.0) {
          std::ostringstream os;
          os << end << " derivative " << r << " " << DescribePoint(g) << " has norm "
             << g.norm() << ": outside the " << sides << "-gon inscribed in the limit disc of "
             << "radius " << hodograph_limit[r - 1] << " (Euclidean limits, eq. 8)";
          return report(Status::kInfeasible, os.str());
        }
        continue;
      }
      for (int d = 0; d < D; ++d) {
        if (std::abs((*state)(d, r - 1)) > hodograph_limit[r - 1]) {
          std::ostringstream os;
          os << end << " derivative " << r << " on " << AxisName(d) << " is "
             << (*state)(d, r - 1) << ", beyond the limit " << hodograph_limit[r - 1];
          return report(Status::kInfeasible, os.str());
        }
      }
    }
  }

  num_segments_ = h;
  dimension_ = D;
  degree_ = n;
  duration_dependent_ = false;
  durations_.assign(input.durations.data(), input.durations.data() + h);
  // The reference polyline: start, the centre of each junction (after the margin), goal.
  linear_reference_ = k >= 2;
  waypoints_.resize(D, h + 1);
  waypoints_.col(0) = input.start;
  for (int j = 0; j + 1 < h; ++j) {
    waypoints_.col(j + 1) =
        0.5 * (boxes[j].min.cwiseMax(boxes[j + 1].min) + boxes[j].max.cwiseMin(boxes[j + 1].max));
  }
  waypoints_.col(h) = input.goal;
  const int num_points = h * D * (n + 1);

  // ---- the points as affine functions of the variables (see the header comment)
  eliminated_ = opt.eliminate_equalities && n >= 2 * std::max(b, c) + 1;
  terms_.clear();
  terms_.reserve(num_points);
  term_begin_.assign(num_points + 1, 0);
  delta_.assign(num_points, 0.0);
  num_variables_ = 0;
  std::vector<Term> composed;
  for (int j = 0; j < h; ++j) {
    for (int d = 0; d < D; ++d) {
      for (int i = 0; i <= n; ++i) {
        const int p = PointIndex(D, n, j, d, i);
        term_begin_[p] = static_cast<int>(terms_.size());
        if (!eliminated_) {
          terms_.push_back({num_variables_++, 1.0});
          continue;
        }
        const bool start_group = j == 0 && i <= b;
        const bool end_group = j == h - 1 && i >= n - b;
        if (start_group || end_group) {
          // c_r = Σ_s C(r,s) Δ^s c_0 at the start; c_{n−r} = Σ_s C(r,s) (−1)^s Δ^s c_{n−s} at
          // the end; Δ^s c = g_s T^s (n−s)!/n! (eq. 9).
          const int r = start_group ? i : n - i;
          const Eigen::MatrixXd& state = start_group ? start_derivatives : end_derivatives;
          const double T = durations_[j];
          double value = start_group ? input.start[d] : input.goal[d];
          for (int order = 1; order <= r; ++order) {
            const double sign = start_group || order % 2 == 0 ? 1.0 : -1.0;
            value += sign * Binomial(r, order) * state(d, order - 1) * std::pow(T, order) /
                     FallingFactorial(n, order);
          }
          delta_[p] = value - ReferencePoint(j, d, i);
        } else if (j > 0 && i <= c) {
          // c_{j,r} = Σ_t (−1)^t [Σ_{s≥t} C(r,s) C(s,t) ρ^s] c_{j−1,n−t} (eq. 10 solved for
          // the first c+1 points of segment j).
          const double rho = durations_[j] / durations_[j - 1];
          double offset = -ReferencePoint(j, d, i);
          composed.clear();
          for (int t = 0; t <= i; ++t) {
            double weight = 0.0;
            for (int sdeg = t; sdeg <= i; ++sdeg) {
              weight += Binomial(i, sdeg) * Binomial(sdeg, t) * std::pow(rho, sdeg);
            }
            if (t % 2 == 1) weight = -weight;
            const int source = PointIndex(D, n, j - 1, d, n - t);
            AddPointTerms(source, weight, &composed, &offset);
            offset += weight * ReferencePoint(j - 1, d, n - t);
          }
          terms_.insert(terms_.end(), composed.begin(), composed.end());
          delta_[p] = offset;
        } else {
          terms_.push_back({num_variables_++, 1.0});
        }
      }
    }
  }
  term_begin_[num_points] = static_cast<int>(terms_.size());
  const int num_variables = num_variables_;

  // ---- objective: P_c = 2·H_j / objective_scale on every (segment, axis) block. The
  // unit-duration matrix is computed once; each segment only rescales it by
  // (T_j / T_ref)^(1−2k), T_ref = the mean duration.
  const double mean_duration =
      std::accumulate(durations_.begin(), durations_.end(), 0.0) / static_cast<double>(h);
  const double falling = FallingFactorial(n, k);
  objective_scale_ =
      opt.normalize_objective ? falling * falling * std::pow(mean_duration, 1 - 2 * k) : 1.0;
  const Eigen::MatrixXd unit_hessian =
      BernsteinEnergyHessian(n, k, 1.0) / (opt.normalize_objective ? falling * falling : 1.0);
  const double reference_duration = opt.normalize_objective ? mean_duration : 1.0;
  std::vector<double> segment_scale(h);
  for (int j = 0; j < h; ++j) {
    segment_scale[j] = 2.0 * std::pow(reference_duration / durations_[j], 2 * k - 1);
  }
  std::vector<Triplet> p_entries;
  QpProblem qp;
  qp.q = Eigen::VectorXd::Zero(num_variables);
  qp.c = 0.0;
  if (!eliminated_) {
    // E = I, δ = 0: P = P_c (upper triangle), q = 0 (P_c r = 0).
    p_entries.reserve(static_cast<std::size_t>(h) * D * (n + 1) * (n + 2) / 2);
    for (int j = 0; j < h; ++j) {
      for (int d = 0; d < D; ++d) {
        const int base = PointIndex(D, n, j, d, 0);
        for (int col = 0; col <= n; ++col) {
          for (int row = 0; row <= col; ++row) {
            const double value = segment_scale[j] * unit_hessian(row, col);
            if (value != 0.0) p_entries.emplace_back(base + row, base + col, value);
          }
        }
      }
    }
  } else {
    // Per (segment, axis) block: the block's points are B = E_blk x + δ_blk; its cost
    // ½BᵀH B adds E_blkᵀ H E_blk to P, E_blkᵀ H δ_blk to q and ½δ_blkᵀ H δ_blk to the constant.
    std::vector<Term> block_terms;
    std::vector<int> owner;  // point (within the block) of each block term
    Eigen::VectorXd block_delta(n + 1);
    for (int j = 0; j < h; ++j) {
      for (int d = 0; d < D; ++d) {
        const int base = PointIndex(D, n, j, d, 0);
        block_terms.clear();
        owner.clear();
        for (int i = 0; i <= n; ++i) {
          for (int t = term_begin_[base + i]; t < term_begin_[base + i + 1]; ++t) {
            block_terms.push_back(terms_[t]);
            owner.push_back(i);
          }
          block_delta[i] = delta_[base + i];
        }
        const Eigen::VectorXd h_delta = segment_scale[j] * (unit_hessian * block_delta);
        qp.c += 0.5 * block_delta.dot(h_delta);
        for (std::size_t a = 0; a < block_terms.size(); ++a) {
          qp.q[block_terms[a].column] += block_terms[a].coefficient * h_delta[owner[a]];
          for (std::size_t e = 0; e < block_terms.size(); ++e) {
            if (block_terms[a].column > block_terms[e].column) continue;  // upper triangle
            const double value = segment_scale[j] * unit_hessian(owner[a], owner[e]) *
                                 block_terms[a].coefficient * block_terms[e].coefficient;
            if (value != 0.0) {
              p_entries.emplace_back(block_terms[a].column, block_terms[e].column, value);
            }
          }
        }
      }
    }
  }

  // ---- rows
  const int hodograph_orders[3] = {opt.limit_velocity ? 1 : 0, opt.limit_acceleration ? 2 : 0,
                                   opt.limit_jerk ? 3 : 0};
  // Eq. 8's rows per hodograph control point: one per axis, or those of the limit polygon.
  const std::vector<LimitPolygonRow> polygon =
      euclidean ? LimitPolygonRows(sides) : std::vector<LimitPolygonRow>();
  const std::size_t limit_rows_per_point = euclidean ? polygon.size() : static_cast<std::size_t>(D);
  std::size_t rows = static_cast<std::size_t>(h) * D * (n + 1);
  for (int r : hodograph_orders) {
    if (r != 0) rows += static_cast<std::size_t>(h) * limit_rows_per_point * (n + 1 - r);
  }
  if (!eliminated_) {
    rows += 2 * static_cast<std::size_t>(D) * (b + 1) + static_cast<std::size_t>(h - 1) * D * (c + 1);
  }
  std::vector<Triplet> a_entries;
  std::vector<double> lower;
  std::vector<double> upper;
  a_entries.reserve(rows * (c + 2));
  lower.reserve(rows);
  upper.reserve(rows);
  labels_.clear();
  labels_.reserve(rows);
  RowWriter writer(*this, &a_entries, &lower, &upper, &labels_);
  // A row without variables that its bounds exclude: the problem is infeasible as built.
  auto violated = [&](const RowLabel& label) {
    // Such rows involve only boundary-fixed points. A hodograph row's bound, v·T^r(n−r)!/n!,
    // grows with T whatever the boundary states, so longer durations can satisfy it; a
    // corridor row moves with T only through nonzero boundary derivatives.
    duration_dependent_ = label.kind != RowLabel::Kind::kCorridor ||
                          start_derivatives.cwiseAbs().maxCoeff() > 0.0 ||
                          end_derivatives.cwiseAbs().maxCoeff() > 0.0;
    return report(Status::kInfeasible,
                  "the boundary states alone violate " + DescribeRow(label) +
                      " (no free control point is left in that row)");
  };

  for (int j = 0; j < h; ++j) {
    const double T = durations_[j];
    for (int d = 0; d < D; ++d) {
      // Eq. 7: the control points (so, by the convex hull, the segment) in box j. The joint
      // point c_{j,n} = c_{j+1,0} (continuity of order 0) gets ONE row, in the junction
      // box j ∩ box j+1: two rows would be identical wherever the boxes share a side, a
      // degenerate active set that breaks active-set polishing.
      for (int i = 0; i <= n; ++i) {
        if (i == 0 && j > 0) continue;  // held by segment j−1's junction row
        double lo = boxes[j].min[d];
        double hi = boxes[j].max[d];
        if (i == n && j + 1 < h) {
          lo = std::max(lo, boxes[j + 1].min[d]);
          hi = std::min(hi, boxes[j + 1].max[d]);
        }
        writer.Begin(lo, hi, {RowLabel::Kind::kCorridor, j, d, i});
        writer.AddDifference(j, d, i, 0, 1.0);
        if (!writer.End()) return violated(writer.label());
      }
      // Eq. 8: |n!/(n−r)! T^(−r) Δ^r c_i| ≤ limit_r, written as |Δ^r c_i| ≤ limit_r T^r (n−r)!/n!.
      if (euclidean) continue;  // the polygon rows below hold both axes at once
      for (int r : hodograph_orders) {
        if (r == 0) continue;
        const double bound = hodograph_limit[r - 1] * std::pow(T, r) / FallingFactorial(n, r);
        for (int i = 0; i + r <= n; ++i) {
          // With elimination, Δ^r c_{j,0} = ρ^r Δ^r c_{j−1,n−r}: segment j−1's last row.
          if (eliminated_ && j > 0 && i == 0 && r <= c) continue;
          writer.Begin(-bound, bound, {HodographKind(r), j, d, i});
          writer.AddDifference(j, d, i, r, 1.0);
          if (!writer.End()) return violated(writer.label());
        }
      }
    }
    if (!euclidean) continue;
    // Eq. 8 with Euclidean limits (limit_polygon.h): every hodograph control point in the
    // K-gon inscribed in the disc of radius limit_r, n·Δ^r c_i ≤ limit_r cos(π/K) T^r (n−r)!/n!
    // (and ≥ −that for the two-sided rows of an even K). The rows mix both axes; the
    // elimination's omitted row is the same (Δ^r c_{j,0} = ρ^r Δ^r c_{j−1,n−r} on both axes).
    const double inradius = LimitPolygonInradius(sides);
    for (int r : hodograph_orders) {
      if (r == 0) continue;
      const double bound =
          hodograph_limit[r - 1] * inradius * std::pow(T, r) / FallingFactorial(n, r);
      for (int i = 0; i + r <= n; ++i) {
        if (eliminated_ && j > 0 && i == 0 && r <= c) continue;
        for (std::size_t f = 0; f < polygon.size(); ++f) {
          RowLabel label{HodographKind(r), j, 0, i};
          label.face = static_cast<int>(f);
          writer.Begin(polygon[f].two_sided ? -bound : -INFINITY, bound, label);
          writer.AddDifference(j, 0, i, r, polygon[f].normal.x());
          writer.AddDifference(j, 1, i, r, polygon[f].normal.y());
          if (!writer.End()) return violated(writer.label());
        }
      }
    }
  }
  if (!eliminated_) {
    // Eq. 9: p^(r)(0) = g0_r and p^(r)(T) = gT_r, as Δ^r c = g_r T^r (n−r)!/n!.
    for (int end = 0; end < 2; ++end) {
      const int j = end == 0 ? 0 : h - 1;
      const double T = durations_[j];
      for (int d = 0; d < D; ++d) {
        for (int r = 0; r <= b; ++r) {
          double value;
          if (r == 0) {
            value = end == 0 ? input.start[d] : input.goal[d];
          } else {
            const double g = end == 0 ? start_derivatives(d, r - 1) : end_derivatives(d, r - 1);
            value = g * std::pow(T, r) / FallingFactorial(n, r);
          }
          writer.Begin(value, value,
                       {end == 0 ? RowLabel::Kind::kStart : RowLabel::Kind::kEnd, j, d, r});
          writer.AddDifference(j, d, end == 0 ? 0 : n - r, r, 1.0);
          writer.End();
        }
      }
    }
    // Eq. 10: p_j^(r)(T_j) = p_{j+1}^(r)(0), times T̄^r (n−r)!/n!.
    for (int j = 0; j + 1 < h; ++j) {
      const double reference = std::min(durations_[j], durations_[j + 1]);
      for (int d = 0; d < D; ++d) {
        for (int r = 0; r <= c; ++r) {
          writer.Begin(0.0, 0.0, {RowLabel::Kind::kContinuity, j, d, r});
          writer.AddDifference(j, d, n - r, r, std::pow(reference / durations_[j], r));
          writer.AddDifference(j + 1, d, 0, r, -std::pow(reference / durations_[j + 1], r));
          writer.End();
        }
      }
    }
  }

  std::ostringstream name;
  name << "bezier_corridor k=" << k << " n=" << n << " h=" << h << " D=" << D
       << (eliminated_ ? " eliminated" : "");
  qp.name = name.str();
  qp.P.resize(num_variables, num_variables);
  qp.P.setFromTriplets(p_entries.begin(), p_entries.end());
  const int m = static_cast<int>(lower.size());
  qp.A.resize(m, num_variables);
  qp.A.setFromTriplets(a_entries.begin(), a_entries.end());
  qp.l = Eigen::Map<const Eigen::VectorXd>(lower.data(), m);
  qp.u = Eigen::Map<const Eigen::VectorXd>(upper.data(), m);
  *problem = std::move(qp);
  if (message) message->clear();
  return Status::kSuccess;
}

void BezierCorridorFormulation::AddPointTerms(int point, double weight, std::vector<Term>* terms,
                                              double* offset) const {
  for (int t = term_begin_[point]; t < term_begin_[point + 1]; ++t) {
    terms->push_back({terms_[t].column, weight * terms_[t].coefficient});
  }
  *offset += weight * delta_[point];
}

Status BezierCorridorFormulation::Recover(const Eigen::VectorXd& x, BezierTrajectory* trajectory,
                                          std::string* message) const {
  auto fail = [message](const std::string& text) {
    if (message) *message = text;
    return Status::kInvalidInput;
  };
  const int D = dimension_;
  const int h = num_segments_;
  const int n = degree_;
  if (h == 0) return fail("no QP has been built");
  if (x.size() != num_variables_) {
    std::ostringstream os;
    os << "solution has " << x.size() << " entries, the bezier_corridor QP has "
       << num_variables_;
    return fail(os.str());
  }
  if (!x.allFinite()) return fail("solution has non-finite entries");
  std::vector<BezierSegment> segments;
  segments.reserve(h);
  Eigen::MatrixXd points(D, n + 1);
  for (int j = 0; j < h; ++j) {
    for (int d = 0; d < D; ++d) {
      for (int i = 0; i <= n; ++i) {
        const int p = PointIndex(D, n, j, d, i);
        double value = ReferencePoint(j, d, i) + delta_[p];
        for (int t = term_begin_[p]; t < term_begin_[p + 1]; ++t) {
          value += terms_[t].coefficient * x[terms_[t].column];
        }
        points(d, i) = value;
      }
    }
    segments.emplace_back(points, durations_[j]);
  }
  *trajectory = BezierTrajectory(std::move(segments));
  return Status::kSuccess;
}

double BezierCorridorFormulation::ReferencePoint(int segment, int axis, int point) const {
  const double from = waypoints_(axis, segment);
  const double to = waypoints_(axis, segment + 1);
  if (!linear_reference_) return 0.5 * (from + to);
  return from + (to - from) * static_cast<double>(point) / degree_;
}

double BezierCorridorFormulation::ReferenceDifference(int segment, int axis, int first,
                                                      int order) const {
  if (order == 0) return ReferencePoint(segment, axis, first);
  if (order == 1 && linear_reference_) {
    return (waypoints_(axis, segment + 1) - waypoints_(axis, segment)) / degree_;
  }
  return 0.0;  // Δ^r of a polynomial of degree < r in i
}

std::vector<TightConstraint> BezierCorridorFormulation::TightestConstraints(
    const QpProblem& problem, const QpSolution& solution, int count) const {
  std::vector<TightConstraint> tight;
  const int m = problem.num_constraints();
  if (count <= 0 || m != static_cast<int>(labels_.size())) return tight;
  Eigen::VectorXd violation = Eigen::VectorXd::Zero(m);
  const bool have_x =
      solution.x.size() == problem.num_variables() && solution.x.allFinite();
  if (have_x) {
    const Eigen::VectorXd Ax = problem.A * solution.x;
    violation = (Ax - problem.u).cwiseMax(problem.l - Ax).cwiseMax(0.0);
  }
  // Equality rows take part in every certificate (they tie the segments together); the
  // inequality rows say which limit or box is too tight.
  double max_dual = 0.0;
  const bool have_y = solution.y.size() == m && solution.y.allFinite();
  if (have_y) {
    for (int i = 0; i < m; ++i) {
      if (!labels_[i].is_equality()) max_dual = std::max(max_dual, std::abs(solution.y[i]));
    }
  }
  const bool by_dual = max_dual > 0.0;
  if (!by_dual && (!have_x || violation.maxCoeff() <= 0.0)) return tight;
  std::vector<int> order;
  for (int i = 0; i < m; ++i) {
    if (!labels_[i].is_equality()) order.push_back(i);
  }
  auto key = [&](int i) { return by_dual ? std::abs(solution.y[i]) : violation[i]; };
  const int kept = std::min<int>(count, static_cast<int>(order.size()));
  std::partial_sort(order.begin(), order.begin() + kept, order.end(),
                    [&](int a, int b) { return key(a) > key(b); });
  for (int r = 0; r < kept; ++r) {
    const int i = order[r];
    if (!(key(i) > 0.0)) break;
    TightConstraint t;
    t.row = i;
    t.label = labels_[i];
    t.weight = by_dual ? std::abs(solution.y[i]) / max_dual : 0.0;
    t.violation = violation[i];
    t.description = DescribeRow(labels_[i]);
    tight.push_back(std::move(t));
  }
  return tight;
}

}  // namespace trajlab
