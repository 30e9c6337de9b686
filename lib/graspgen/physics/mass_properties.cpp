#include "graspgen/physics/mass_properties.hpp"

#include <Eigen/Eigenvalues>

#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {

// principal frame of an inertia tensor about com (right-handed axes, moments ascending)
void principalFrame(MassProperties& m) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(m.inertia_com);
  Mat3 R = es.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  // a deterministic sign per axis: the largest component of each axis positive
  for (int k = 0; k < 2; ++k) {
    Eigen::Index i;
    R.col(k).cwiseAbs().maxCoeff(&i);
    if (R(i, k) < 0) R.col(k) = -R.col(k);
  }
  R.col(2) = R.col(0).cross(R.col(1));
  m.principal = es.eigenvalues();
  m.X_OB = Pose::Identity();
  m.X_OB.linear() = R;
  m.X_OB.translation() = m.com_O;
}

}  // namespace

MassProperties massProperties(const TriangleMesh& mesh, bool mesh_closed, double mass) {
  if (!(mass > 0)) throw Error({}, "mass", "expected a positive object mass, got " + std::to_string(mass), "use e.g. 0.2 (kg)");
  MassProperties m;
  m.mass = mass;
  // second moments of the solid: integrals of 1, x, and x x^T over the volume (unit density)
  double V = 0;
  Vec3 S = Vec3::Zero();
  Mat3 C = Mat3::Zero();  // covariance integral: int x x^T dV
  if (mesh_closed) {
    // tetrahedron (0, a, b, c): volume det/6, first moment V (a+b+c)/4,
    // int x x^T = det/120 (sum_i v_i v_i^T + (sum_i v_i)(sum_i v_i)^T)
    const Vec3 ref = mesh.bounds().centre();  // about the box centre, for round-off
    for (const auto& t : mesh.triangles) {
      const Vec3 a = mesh.vertices[t[0]] - ref, b = mesh.vertices[t[1]] - ref, c = mesh.vertices[t[2]] - ref;
      const double det = a.dot(b.cross(c));
      V += det / 6.0;
      S += det / 24.0 * (a + b + c);
      const Vec3 s = a + b + c;
      C += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    if (V > 0) {
      m.from_mesh = true;
      m.volume = V;
      const Vec3 com = S / V;
      const Mat3 Ccom = C / V - com * com.transpose();  // per unit volume, about the centre of mass
      m.inertia_com = mass * (Ccom.trace() * Mat3::Identity() - Ccom);
      m.com_O = com + ref;
    }
  }
  if (!m.from_mesh) {
    const Aabb b = mesh.bounds();
    const Vec3 e = b.size().cwiseMax(1e-6);
    m.volume = e.prod();
    m.com_O = b.centre();
    m.inertia_com = (mass / 12.0 * Vec3(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(),
                                        e.x() * e.x() + e.y() * e.y())).asDiagonal();
  }
  principalFrame(m);
  return m;
}

}  // namespace graspgen
