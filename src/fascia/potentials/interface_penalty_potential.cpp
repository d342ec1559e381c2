#include <algorithm>
#include <functional>
#include <span>
#include <utility>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/math/rotation.hpp"
#include "fascia/model/model.hpp"
#include "fascia/potentials/force_potentials.hpp"

namespace fascia {

namespace {

/// One frame's share of a penalty point: the frame's slot in the point's stencil, its side
/// (+1 or -1), and the table entry that skins the point.
struct Share {
  int slot = 0;
  double sign = 1.0;
  const SkinningTable* table = nullptr;
  int entry = 0;
};

/// A frame's signed Jacobian summed over the sides, \f$G_a = \sum \pm w [I, -[a]_\times] =
/// [c I, -[\beta]_\times]\f$ with \f$c = \sum \pm w\f$ and \f$\beta = \sum \pm w a\f$: two numbers
/// and a vector instead of a 3x6 matrix, so that its products are written out.
struct SignedJacobian {
  double c = 0.0;
  Vec3 beta = Vec3::Zero();
  /// \f$G x\f$ for a frame's 6-vector x (translation, rotation).
  Vec3 times(const Vec6& x) const { return c * x.head<3>() - beta.cross(x.tail<3>()); }
  /// \f$G^T v\f$.
  Vec6 transpose_times(const Vec3& v) const {
    Vec6 out;
    out << c * v, beta.cross(v);
    return out;
  }
};

/// Adds \f$k\, G_a^T G_b\f$ to a 6x6 block, written out: \f$c_a c_b I\f$ upper left,
/// \f$-c_a [\beta_b]_\times\f$ upper right, \f$c_b [\beta_a]_\times\f$ lower left, and
/// \f$(\beta_a \cdot \beta_b) I - \beta_b \beta_a^T\f$ lower right
/// (\f$-[a]_\times [b]_\times = (a \cdot b) I - b a^T\f$). Entry by entry: through `skew` and
/// Eigen's block expressions the hanging block's static step took 380 instead of 300 ms.
void add_gauss_newton_block(double k, const SignedJacobian& a, const SignedJacobian& b, Mat6& out) {
  const double cc = k * a.c * b.c;
  const double dot = k * a.beta.dot(b.beta);
  const Vec3 kb = k * b.beta;
  for (int i = 0; i < 3; ++i) {
    out(i, i) += cc;
    out(3 + i, 3 + i) += dot;
    for (int j = 0; j < 3; ++j) out(3 + i, 3 + j) -= kb[i] * a.beta[j];
  }
  // -c_a [β_b]× in the upper right, c_b [β_a]× in the lower left.
  const Vec3 u = k * a.c * b.beta;
  const Vec3 l = k * b.c * a.beta;
  out(0, 4) += u.z(), out(0, 5) -= u.y(), out(1, 3) -= u.z(), out(1, 5) += u.x(), out(2, 3) += u.y(), out(2, 4) -= u.x();
  out(3, 1) -= l.z(), out(3, 2) += l.y(), out(4, 0) += l.z(), out(4, 2) -= l.x(), out(5, 0) -= l.y(), out(5, 1) += l.x();
}

/// One side of the penalty points: a table that skins each point, and its sign in the gap.
struct PenaltySide {
  const SkinningTable* table = nullptr;
  double sign = 1.0;
};

/// What a penalty acts on: `count` points, each skinned by every side; the gap of point q is
/// \f$g_q = \sum_{sides} \pm u(q) + c_q\f$ with the constant \f$c_q\f$ = offset(q), and its stiffness
/// \f$k_q\f$ = stiffness(q) (N/m); both read the model when called, so a target may move between calls.
struct PenaltyPoints {
  std::string_view name;
  int body = -1;
  EnergyPart part = EnergyPart::Internal;
  StencilKey key;
  std::vector<PenaltySide> sides;
  int count = 0;
  std::function<double(int)> stiffness;
  std::function<Vec3(int)> offset;  ///< empty: no constant
};

/// A penalty on the gaps of points between displacement fields, or between one field and fixed
/// targets: \f$\Pi = \tfrac12 \sum_q k_q |g_q|^2\f$. With \f$f = k g\f$ and the point Jacobians
/// \f$J\f$, the gradient is \f$\pm J^T f\f$ and the Hessian \f$k\, G_a^T G_b\f$ (\f$G_a\f$: frame a's
/// signed Jacobian summed over the sides) plus, on each rotation block, the load stiffness of a
/// force \f$\mp f\f$ at the frame's lever arm (forces/external_loads.hpp). Two uses: the tie of a
/// tissue to its organs (builders/tissue_interface.hpp; \f$k_q = \beta_q A_q\f$,
/// \f$g_q = u_t(q) - u_o(q)\f$), and the springs that grab bodies (Model::grabs;
/// \f$g_q = \bar p_q + u(q) - t_q\f$).
class PenaltyPointsPotential final : public Potential {
 public:
  explicit PenaltyPointsPotential(PenaltyPoints points) : m_in(std::move(points)) {
    for (int q = 0; q < m_in.count; ++q) add_stencil(q);
  }

  std::string_view name() const override { return m_in.name; }
  int body() const override { return m_in.body; }
  EnergyPart part() const override { return m_in.part; }

  void declare_stencils(PatternBuilder& pattern) const override {
    pattern.declare(m_in.key, [this] { return m_stencils; });
  }

  /// The signed Jacobians of the point being evaluated (signed_jacobians).
  struct Workspace final : PotentialWorkspace {
    std::vector<SignedJacobian> jacobians;
  };

  std::unique_ptr<PotentialWorkspace> make_workspace() const override { return std::make_unique<Workspace>(); }

  void evaluate(const PotentialState& at, const PotentialRequest& rq, PotentialWorkspace& work) const override {
    const StencilBlocks* blocks = rq.hessian ? &rq.pattern->blocks(m_in.key) : nullptr;
    for (int q = 0; q < m_in.count; ++q) {
      const double k = stiffness(q);
      const Vec3 f = k * gap(q, at.rotations);
      if (rq.energy) *rq.energy += 0.5 * f.dot(f) / k;
      if (rq.gradient || rq.gradient_magnitude) add_gradient(q, f, at.rotations, rq);
      if (rq.hessian) add_hessian(q, k, f, at.rotations, rq.geometric, blocks->of(q), *rq.hessian, work);
    }
  }

  void apply_hessian(const PotentialState& at, GeometricStiffness mode, const VecX& x, VecX& y,
                     PotentialWorkspace& work) const override {
    for (int q = 0; q < m_in.count; ++q) {
      const double k = stiffness(q);
      const Vec3 f = k * gap(q, at.rotations);
      const std::vector<SignedJacobian>& g = signed_jacobians(q, at.rotations, work);
      Vec3 v = Vec3::Zero();
      for (int a = 0; a < frames_of(q); ++a) v += g[static_cast<std::size_t>(a)].times(x.segment<6>(6 * frame(q, a)));
      v *= k;
      for (int a = 0; a < frames_of(q); ++a) y.segment<6>(6 * frame(q, a)) += g[static_cast<std::size_t>(a)].transpose_times(v);
      if (mode == GeometricStiffness::Off) continue;
      for (const Share& s : shares(q)) {
        const int i = frame(q, s.slot);
        y.segment<3>(6 * i + 3) += load_stiffness(s, f, at.rotations, mode) * x.segment<3>(6 * i + 3);
      }
    }
  }

  void add_hessian_diagonal(const PotentialState& at, GeometricStiffness mode, std::vector<Mat6>& out,
                            PotentialWorkspace& work) const override {
    for (int q = 0; q < m_in.count; ++q) {
      const double k = stiffness(q);
      const Vec3 f = k * gap(q, at.rotations);
      const std::vector<SignedJacobian>& g = signed_jacobians(q, at.rotations, work);
      for (int a = 0; a < frames_of(q); ++a) {
        const SignedJacobian& ga = g[static_cast<std::size_t>(a)];
        add_gauss_newton_block(k, ga, ga, out[static_cast<std::size_t>(frame(q, a))]);
      }
      if (mode == GeometricStiffness::Off) continue;
      for (const Share& s : shares(q))
        out[static_cast<std::size_t>(frame(q, s.slot))].bottomRightCorner<3, 3>() += load_stiffness(s, f, at.rotations, mode);
    }
  }

 private:
  /// The stencil of point q: the distinct frames of every side, and each entry's slot in it.
  void add_stencil(int q) {
    std::vector<int> frames;
    for (const PenaltySide& side : m_in.sides)
      for (int e = side.table->begin(q); e < side.table->end(q); ++e) {
        const int i = side.table->frame[static_cast<std::size_t>(e)];
        auto it = std::find(frames.begin(), frames.end(), i);
        if (it == frames.end()) it = frames.insert(frames.end(), i);
        m_shares.push_back({static_cast<int>(it - frames.begin()), side.sign, side.table, e});
      }
    m_stencils.add(frames.begin(), frames.end());
    m_share_offset.push_back(static_cast<int>(m_shares.size()));
  }

  double stiffness(int q) const { return m_in.stiffness(q); }
  int frames_of(int q) const { return m_stencils.frames_of(q); }
  int frame(int q, int slot) const { return m_stencils.frame[static_cast<std::size_t>(m_stencils.offset[static_cast<std::size_t>(q)] + slot)]; }
  std::span<const Share> shares(int q) const {
    return {m_shares.data() + m_share_offset[static_cast<std::size_t>(q)], m_shares.data() + m_share_offset[static_cast<std::size_t>(q) + 1]};
  }

  /// \f$\sum \pm u(q) + c_q\f$ from the displacements (the sides share the rest point, and their
  /// weights are partitions of unity), so that no large coordinate cancels.
  Vec3 gap(int q, const FrameRotations& r) const {
    Vec3 g = m_in.offset ? m_in.offset(q) : Vec3::Zero();
    for (const PenaltySide& side : m_in.sides) g += side.sign * skinned_displacement(*side.table, q, r);
    return g;
  }

  static Vec3 lever(const Share& s, const FrameRotations& r) { return lever_arm(*s.table, s.entry, r); }
  static double weight(const Share& s) { return s.table->weight[static_cast<std::size_t>(s.entry)]; }

  /// \f$G_a = \sum \pm J\f$ over the entries of frame slot a, in the workspace (no allocation in
  /// the time step once warm).
  const std::vector<SignedJacobian>& signed_jacobians(int q, const FrameRotations& r, PotentialWorkspace& work) const {
    std::vector<SignedJacobian>& jacobians = workspace_of<Workspace>(work).jacobians;
    jacobians.assign(static_cast<std::size_t>(frames_of(q)), SignedJacobian{});
    for (const Share& s : shares(q)) {
      SignedJacobian& g = jacobians[static_cast<std::size_t>(s.slot)];
      const SignedJacobian one = share_jacobian(s, r);
      g.c += one.c;
      g.beta += one.beta;
    }
    return jacobians;
  }

  /// One share's \f$\pm J = \pm w [I, -[a]_\times]\f$.
  static SignedJacobian share_jacobian(const Share& s, const FrameRotations& r) {
    const double w = s.sign * weight(s);
    return {w, w * lever(s, r)};
  }

  /// The rotation block of \f$\pm f \cdot \delta^2 p\f$: the load stiffness of a force \f$\mp f\f$
  /// at the lever arm \f$b = w a\f$ (add_frame_potential in forces/external_loads.cpp).
  static Mat3 load_stiffness(const Share& s, const Vec3& f, const FrameRotations& r, GeometricStiffness mode) {
    const Vec3 b = weight(s) * lever(s, r);
    Mat3 h = s.sign * (0.5 * (b * f.transpose() + f * b.transpose()) - f.dot(b) * Mat3::Identity());
    if (mode == GeometricStiffness::Full) h -= 0.5 * skew(s.sign * b.cross(f));
    return h;
  }

  void add_gradient(int q, const Vec3& f, const FrameRotations& r, const PotentialRequest& rq) const {
    for (const Share& s : shares(q)) {
      const Vec6 g = share_jacobian(s, r).transpose_times(f);
      const int i = frame(q, s.slot);
      if (rq.gradient) rq.gradient->segment<6>(6 * i) += g;
      if (rq.gradient_magnitude) rq.gradient_magnitude->segment<6>(6 * i) += g.cwiseAbs();
    }
  }

  void add_hessian(int q, double k, const Vec3& f, const FrameRotations& r, GeometricStiffness mode, const int* block,
                   BlockSparseMatrix& h, PotentialWorkspace& work) const {
    const std::vector<SignedJacobian>& g = signed_jacobians(q, r, work);
    const int n = frames_of(q);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        add_gauss_newton_block(k, g[static_cast<std::size_t>(a)], g[static_cast<std::size_t>(b)], h.block(block[a * n + b]));
    if (mode == GeometricStiffness::Off) return;
    for (const Share& s : shares(q)) h.block(block[s.slot * n + s.slot]).bottomRightCorner<3, 3>() += load_stiffness(s, f, r, mode);
  }

  PenaltyPoints m_in;
  StencilTable m_stencils;
  std::vector<Share> m_shares;
  std::vector<int> m_share_offset = {0};
};

}  // namespace

std::unique_ptr<Potential> make_interface_penalty_potential(const Model& model, int index) {
  const TissueInterface& in = model.interfaces.at(static_cast<std::size_t>(index));
  PenaltyPoints points;
  points.name = "interface_penalty";
  points.body = in.tissue;
  points.key = {StencilKind::InterfacePoints, in.tissue};
  points.sides = {{&in.tissue_side, 1.0}, {&in.organ_side, -1.0}};
  points.count = in.size();
  points.stiffness = [&in](int q) { return in.stiffness[static_cast<std::size_t>(q)] * in.area[static_cast<std::size_t>(q)]; };
  return std::make_unique<PenaltyPointsPotential>(std::move(points));
}

std::unique_ptr<Potential> make_grab_springs_potential(const Model& model) {
  const GrabSprings& grabs = model.grabs;
  PenaltyPoints points;
  points.name = "grab_springs";
  points.part = EnergyPart::External;
  points.key = {StencilKind::GrabSprings, 0};
  points.sides = {{&grabs.points, 1.0}};
  points.count = grabs.size();
  points.stiffness = [&grabs](int q) { return grabs.stiffness[static_cast<std::size_t>(q)]; };
  points.offset = [&grabs](int q) {
    return Vec3(grabs.points.rest_position[static_cast<std::size_t>(q)] - grabs.target[static_cast<std::size_t>(q)]);
  };
  return std::make_unique<PenaltyPointsPotential>(std::move(points));
}

}  // namespace fascia
