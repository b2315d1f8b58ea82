#include "host/state/fabric.hpp"

#include <cmath>

#include "kernels/contact_law.hpp"

namespace cohdem {
namespace {

// A symmetric 2x2 tensor (1/2) c I + (a / 4) [[cos 2 t, sin 2 t], [sin 2 t, -cos 2 t]]: its
// anisotropy a and direction t from its deviator.
void deviator_form(double d11, double d22, double d12, double& a, double& theta) {
  a = 2.0 * std::hypot(d11 - d22, 2.0 * d12);
  theta = 0.5 * std::atan2(2.0 * d12, d11 - d22);
}

}  // namespace

Fabric fabric_of(const SystemState& st) {
  const ParticleSnapshot& p = st.particles;
  const ContactSnapshot& c = st.contacts;
  const PeriodicCell cell = periodic_cell_of(st.cell);
  Fabric f;
  double n11 = 0, n22 = 0, n12 = 0, fn = 0;  // sums of n n, F_N n n, F_N
  double t11 = 0, t22 = 0, t12 = 0;          // sums of F_T (t n + n t) / 2
  double f11 = 0, f22 = 0, f12 = 0;
  for (int q = 0; q < c.size(); ++q) {
    if (!(c.state[q] & kContact)) continue;
    double rx, ry;
    cell.separation(p.sx[c.i[q]], p.sy[c.i[q]], p.sx[c.j[q]], p.sy[c.j[q]], rx, ry);
    const double r = std::hypot(rx, ry), nx = rx / r, ny = ry / r, tx = -ny, ty = nx;
    const double force = c.normal_force[q], ft = c.tangential_force[q];
    ++f.contacts;
    f11 += nx * nx;
    f22 += ny * ny;
    f12 += nx * ny;
    fn += force;
    n11 += force * nx * nx;
    n22 += force * ny * ny;
    n12 += force * nx * ny;
    t11 += ft * tx * nx;
    t22 += ft * ty * ny;
    t12 += 0.5 * ft * (tx * ny + ty * nx);
  }
  if (f.contacts == 0) return f;
  const double m = f.contacts;
  f.f11 = f11 / m;
  f.f22 = f22 / m;
  f.f12 = f12 / m;
  deviator_form(f.f11, f.f22, f.f12, f.a_c, f.theta_c);
  const double mean_fn = fn / m;
  if (mean_fn == 0.0) return f;
  // The normal-force tensor over <F_N> is the fabric plus the normal forces' own deviator.
  deviator_form(n11 / fn - f.f11, n22 / fn - f.f22, n12 / fn - f.f12, f.a_n, f.theta_n);
  deviator_form(t11 / fn, t22 / fn, t12 / fn, f.a_t, f.theta_t);
  return f;
}

}  // namespace cohdem
