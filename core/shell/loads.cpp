#include "core/shell/loads.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/error.h"

namespace ps::shell {

namespace {

Eigen::Matrix3d skew(const Vec3& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

Vec3 finite_vec(const Vec3& v, const char* what, double t) {
  require(v.allFinite(), std::string(what) + ": the load schedule returned a non-finite value at t = " + std::to_string(t));
  return v;
}

}  // namespace

void Loads::force(const std::vector<ShapeValues>& at, VecSchedule total) {
  require(!at.empty(), "force: the selection is empty");
  require(bool(total), "force: no force given");
  forces_.push_back({at, std::move(total)});
}

void Loads::pressure(ScalarSchedule p) {
  require(bool(p), "pressure: no pressure given");
  pressures_.push_back(std::move(p));
}

void Loads::surface_load(VecSchedule q) {
  require(bool(q), "surface_load: no load given");
  surface_.push_back(std::move(q));
}

void Loads::gravity(VecSchedule g) {
  require(bool(g), "gravity: no acceleration given");
  gravity_.push_back(std::move(g));
}

void Loads::moment(const std::vector<ShapeValues>& at, const std::vector<Vec3>& X, VecSchedule total) {
  require(!at.empty(), "moment: the selection is empty");
  require(bool(total), "moment: no couple given");
  Vec3 M = total(0);
  if (M.norm() == 0) M = total(1);
  require(M.allFinite() && M.norm() > 0,
          "moment: the couple must be nonzero at t = 0 or t = 1 (its direction fixes the rotation axis)");
  Moment mo;
  mo.axis = M.normalized();
  mo.total = std::move(total);
  for (const auto& s : at) {
    const Vec3 a1 = s.combine(s.N1, X), a2 = s.combine(s.N2, X);
    const Vec3 a3 = a1.cross(a2).normalized();
    // The surface tangent perpendicular to the axis: it is what the couple turns.
    const Vec3 t = a3.cross(mo.axis);
    require(t.norm() > 1e-8, "moment: a couple about the surface normal (drilling) does no work on a Kirchhoff-Love shell");
    Eigen::Matrix2d A;
    A << a1.dot(a1), a1.dot(a2), a1.dot(a2), a2.dot(a2);
    const Eigen::Vector2d d = A.ldlt().solve(Eigen::Vector2d(a1.dot(t), a2.dot(t)));
    MomentPoint p;
    p.nodes = s.nodes;
    p.dn = d[0] * s.N1 + d[1] * s.N2;
    const Vec3 an = s.combine(p.dn, X);
    const Vec3 proj = an - an.dot(mo.axis) * mo.axis;
    require(proj.norm() > 0, "moment: degenerate edge tangent");
    p.e1 = proj.normalized();
    p.e2 = mo.axis.cross(p.e1);
    mo.points.push_back(std::move(p));
  }
  moments_.push_back(std::move(mo));
}

bool Loads::empty() const {
  return forces_.empty() && pressures_.empty() && surface_.empty() && gravity_.empty() && moments_.empty();
}

double Loads::angle(const MomentPoint& p, const Eigen::VectorXd& u, const std::vector<Vec3>& X, Vec3* a_out) const {
  Vec3 a = Vec3::Zero();
  for (std::size_t k = 0; k < p.nodes.size(); ++k) {
    const int I = p.nodes[k];
    a += p.dn[Eigen::Index(k)] * (X[std::size_t(I)] + u.segment<3>(3 * I));
  }
  if (a_out) *a_out = a;
  const double raw = std::atan2(a.dot(p.e2), a.dot(p.e1));
  return p.branch + std::remainder(raw - p.branch, 2 * M_PI);
}

LoadEvaluation Loads::evaluate(const Assembler& as, const Eigen::VectorXd& u, double t, bool tangent,
                               double scale) const {
  const int n = as.dofs();
  const MechanicsModel& model = as.model();
  const bool nonlinear = as.kinematics() == Kinematics::nonlinear;
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd& uc = nonlinear ? u : u0;  // linear: loads act on the reference configuration
  LoadEvaluation out;
  out.force = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> trips;

  for (const auto& f : forces_) {
    const Vec3 F = scale * finite_vec(f.total(t), "force", t) / double(f.at.size());
    for (const auto& s : f.at)
      for (int k = 0; k < s.size(); ++k) out.force.segment<3>(3 * s.nodes[std::size_t(k)]) += s.N[k] * F;
  }

  Vec3 body = Vec3::Zero(), surf = Vec3::Zero();
  double p = 0;
  for (const auto& g : gravity_) body += finite_vec(g(t), "gravity", t);
  for (const auto& q : surface_) surf += finite_vec(q(t), "surface_load", t);
  for (const auto& pr : pressures_) p += pr(t);
  require(std::isfinite(p), "pressure: the load schedule returned a non-finite value at t = " + std::to_string(t));
  const Vec3 dead = scale * (as.material().density * as.material().thickness * body + surf);
  p *= scale;
  if (dead.norm() > 0 || p != 0) {
    const auto& refs = as.reference_points();
    for (std::size_t q = 0; q < model.quadrature.size(); ++q) {
      const QuadraturePoint& qp = model.quadrature[q];
      const auto& s = qp.shape;
      const double wA = qp.weight * refs[q].frame.jacobian;
      Vec3 c = Vec3::Zero(), a1 = refs[q].frame.a1, a2 = refs[q].frame.a2;
      if (p != 0) {
        if (nonlinear) {
          a1 = a2 = Vec3::Zero();
          for (int k = 0; k < s.size(); ++k) {
            const int I = s.nodes[std::size_t(k)];
            const Vec3 x = model.reference[std::size_t(I)] + uc.segment<3>(3 * I);
            a1 += s.N1[k] * x;
            a2 += s.N2[k] * x;
          }
        }
        c = p * qp.weight * a1.cross(a2);  // p a3 dA = p a1 × a2 dθ
      }
      for (int k = 0; k < s.size(); ++k)
        out.force.segment<3>(3 * s.nodes[std::size_t(k)]) += s.N[k] * (wA * dead + c);
      if (p != 0 && nonlinear && tangent) {
        // ∂(a1 × a2)/∂x_J = −[a2]× φ_J,1 + [a1]× φ_J,2
        const Eigen::Matrix3d S1 = -skew(a2), S2 = skew(a1);
        for (int l = 0; l < s.size(); ++l) {
          const Eigen::Matrix3d dJ = p * qp.weight * (S1 * s.N1[l] + S2 * s.N2[l]);
          for (int k = 0; k < s.size(); ++k)
            for (int r = 0; r < 3; ++r)
              for (int cc = 0; cc < 3; ++cc)
                trips.emplace_back(3 * s.nodes[std::size_t(k)] + r, 3 * s.nodes[std::size_t(l)] + cc, s.N[k] * dJ(r, cc));
        }
        out.symmetric = false;
      }
    }
  }

  for (const auto& mo : moments_) {
    const Vec3 Mt = finite_vec(mo.total(t), "moment", t);
    const double mag = scale * Mt.dot(mo.axis) / double(mo.points.size());
    if (mag == 0) continue;
    for (const auto& pt : mo.points) {
      Vec3 a;
      angle(pt, uc, model.reference, &a);
      const double c = a.dot(pt.e1), s = a.dot(pt.e2), rho2 = c * c + s * s;
      require(rho2 > 0, "moment: the edge tangent has collapsed onto the rotation axis");
      const Vec3 g = (c * pt.e2 - s * pt.e1) / rho2;  // ∂φ/∂a
      for (std::size_t k = 0; k < pt.nodes.size(); ++k)
        out.force.segment<3>(3 * pt.nodes[k]) += mag * pt.dn[Eigen::Index(k)] * g;
      if (nonlinear && tangent) {
        const Vec3 r = c * pt.e1 + s * pt.e2;
        const Eigen::Matrix3d H = -(g * r.transpose() + r * g.transpose()) / rho2;
        for (std::size_t k = 0; k < pt.nodes.size(); ++k)
          for (std::size_t l = 0; l < pt.nodes.size(); ++l) {
            const double w = mag * pt.dn[Eigen::Index(k)] * pt.dn[Eigen::Index(l)];
            for (int rr = 0; rr < 3; ++rr)
              for (int cc = 0; cc < 3; ++cc) trips.emplace_back(3 * pt.nodes[k] + rr, 3 * pt.nodes[l] + cc, w * H(rr, cc));
          }
      }
    }
  }
  if (!trips.empty()) {
    out.tangent.resize(n, n);
    out.tangent.setFromTriplets(trips.begin(), trips.end());
    out.has_tangent = true;
  }
  return out;
}

double Loads::work(const Assembler& as, const Eigen::VectorXd& u, double t, double scale) const {
  // Moments: M·k φ; all other loads: f·u (f at the current configuration for follower pressure).
  Loads others = *this;
  others.moments_.clear();
  double w = 0;
  if (!others.empty()) w += others.evaluate(as, u, t, false, scale).force.dot(u);
  for (const auto& mo : moments_) {
    const double mag = scale * mo.total(t).dot(mo.axis) / double(mo.points.size());
    for (const auto& pt : mo.points) {
      const double phi = as.kinematics() == Kinematics::nonlinear ? angle(pt, u, as.model().reference, nullptr) : 0.0;
      if (as.kinematics() == Kinematics::nonlinear) {
        w += mag * phi;
      } else {
        // Linear: the rotation is the linearized one, g(ref)·δa.
        Vec3 a;
        angle(pt, Eigen::VectorXd::Zero(as.dofs()), as.model().reference, &a);
        const double c = a.dot(pt.e1), s = a.dot(pt.e2);
        const Vec3 g = (c * pt.e2 - s * pt.e1) / (c * c + s * s);
        Vec3 da = Vec3::Zero();
        for (std::size_t k = 0; k < pt.nodes.size(); ++k) da += pt.dn[Eigen::Index(k)] * u.segment<3>(3 * pt.nodes[k]);
        w += mag * g.dot(da);
      }
    }
  }
  return w;
}

void Loads::accept(const Assembler& as, const Eigen::VectorXd& u) {
  if (as.kinematics() != Kinematics::nonlinear) return;
  for (auto& mo : moments_)
    for (auto& pt : mo.points) pt.branch = angle(pt, u, as.model().reference, nullptr);
}

std::vector<double> Loads::moment_rotations(const Assembler& as, const Eigen::VectorXd& u) const {
  std::vector<double> r;
  for (const auto& mo : moments_)
    for (const auto& pt : mo.points) r.push_back(angle(pt, u, as.model().reference, nullptr));
  return r;
}

std::vector<double> Loads::moment_branches(std::size_t k) const {
  require(k < moments_.size(), "moment " + std::to_string(k) + " does not exist");
  std::vector<double> b;
  for (const auto& pt : moments_[k].points) b.push_back(pt.branch);
  return b;
}

void Loads::set_moment_branches(std::size_t k, const std::vector<double>& branches) {
  require(k < moments_.size(), "moment " + std::to_string(k) + " does not exist");
  require(branches.size() == moments_[k].points.size(),
          "moment " + std::to_string(k) + " has " + std::to_string(moments_[k].points.size()) + " points, " +
              std::to_string(branches.size()) + " rotations given");
  for (std::size_t i = 0; i < branches.size(); ++i) moments_[k].points[i].branch = branches[i];
}

}  // namespace ps::shell
