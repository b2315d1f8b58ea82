#include "snapshot.hpp"

#include <stdexcept>

#include "contact_law.hpp"

namespace cohdem {
namespace {

template <class View>
auto host_of(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

}  // namespace

void ParticleSnapshot::resize(int n) {
  for (auto* a : {&sx, &sy, &vx, &vy, &theta, &omega, &diameter, &mass, &inertia, &fx, &fy, &torque}) {
    a->assign(n, 0.0);
  }
}

ParticleSnapshot copy_to_host(const Particles& p) {
  ParticleSnapshot out;
  const int n = p.size();
  out.resize(n);
  auto s = host_of(p.reduced_position()), v = host_of(p.velocity()), f = host_of(p.force());
  auto theta = host_of(p.rotation()), omega = host_of(p.angular_velocity()), d = host_of(p.diameter());
  auto m = host_of(p.mass()), inertia = host_of(p.inertia()), torque = host_of(p.torque());
  for (int k = 0; k < n; ++k) {
    out.sx[k] = s(k, 0);
    out.sy[k] = s(k, 1);
    out.vx[k] = v(k, 0);
    out.vy[k] = v(k, 1);
    out.fx[k] = f(k, 0);
    out.fy[k] = f(k, 1);
    out.theta[k] = theta(k);
    out.omega[k] = omega(k);
    out.diameter[k] = d(k);
    out.mass[k] = m(k);
    out.inertia[k] = inertia(k);
    out.torque[k] = torque(k);
  }
  return out;
}

void copy_to_device(const ParticleSnapshot& in, Particles& p) {
  const int n = in.size();
  if (p.size() != n) p.resize(n);
  auto s = Kokkos::create_mirror_view(p.reduced_position()), v = Kokkos::create_mirror_view(p.velocity());
  auto f = Kokkos::create_mirror_view(p.force());
  auto theta = Kokkos::create_mirror_view(p.rotation()), omega = Kokkos::create_mirror_view(p.angular_velocity());
  auto d = Kokkos::create_mirror_view(p.diameter()), m = Kokkos::create_mirror_view(p.mass());
  auto inertia = Kokkos::create_mirror_view(p.inertia()), torque = Kokkos::create_mirror_view(p.torque());
  for (int k = 0; k < n; ++k) {
    s(k, 0) = in.sx[k];
    s(k, 1) = in.sy[k];
    v(k, 0) = in.vx[k];
    v(k, 1) = in.vy[k];
    f(k, 0) = in.fx[k];
    f(k, 1) = in.fy[k];
    theta(k) = in.theta[k];
    omega(k) = in.omega[k];
    d(k) = in.diameter[k];
    m(k) = in.mass[k];
    inertia(k) = in.inertia[k];
    torque(k) = in.torque[k];
  }
  Kokkos::deep_copy(p.reduced_position(), s);
  Kokkos::deep_copy(p.velocity(), v);
  Kokkos::deep_copy(p.force(), f);
  Kokkos::deep_copy(p.rotation(), theta);
  Kokkos::deep_copy(p.angular_velocity(), omega);
  Kokkos::deep_copy(p.diameter(), d);
  Kokkos::deep_copy(p.mass(), m);
  Kokkos::deep_copy(p.inertia(), inertia);
  Kokkos::deep_copy(p.torque(), torque);
  pack_kinematics(p);
}

ContactSnapshot copy_to_host(const Contacts& c) {
  ContactSnapshot out;
  auto i = host_of(c.first_index());
  auto j = host_of(c.second_index());
  auto state = host_of(c.state());
  auto fn = host_of(c.normal_force());
  auto ft = host_of(c.tangential_force());
  auto g = host_of(c.rolling_moment());
  for (int p = 0; p < c.size(); ++p) {
    if (state(p) == kNoInteraction) continue;
    out.i.push_back(i(p));
    out.j.push_back(j(p));
    out.state.push_back(state(p));
    out.normal_force.push_back(fn(p));
    out.tangential_force.push_back(ft(p));
    out.rolling_moment.push_back(g(p));
  }
  return out;
}

void copy_to_device(const ContactSnapshot& in, int n_particles, Contacts& c) {
  const int n_pairs = in.size();
  c.allocate(n_particles, n_pairs);
  auto i = Kokkos::create_mirror_view(c.first_index());
  auto j = Kokkos::create_mirror_view(c.second_index());
  auto off = Kokkos::create_mirror_view(c.first_offset());
  auto state = Kokkos::create_mirror_view(c.state());
  auto fn = Kokkos::create_mirror_view(c.normal_force());
  auto ft = Kokkos::create_mirror_view(c.tangential_force());
  auto g = Kokkos::create_mirror_view(c.rolling_moment());
  int row = 0;
  for (int p = 0; p < n_pairs; ++p) {
    if (in.i[p] < 0 || in.j[p] >= n_particles || in.i[p] >= in.j[p] ||
        (p > 0 && (in.i[p] < in.i[p - 1] || (in.i[p] == in.i[p - 1] && in.j[p] <= in.j[p - 1])))) {
      throw std::runtime_error("contact list is not a sorted list of pairs i < j of existing disks");
    }
    while (row <= in.i[p]) off(row++) = p;
    i(p) = in.i[p];
    j(p) = in.j[p];
    state(p) = in.state[p];
    fn(p) = in.normal_force[p];
    ft(p) = in.tangential_force[p];
    g(p) = in.rolling_moment[p];
  }
  while (row <= n_particles) off(row++) = n_pairs;
  Kokkos::deep_copy(c.first_index(), i);
  Kokkos::deep_copy(c.second_index(), j);
  Kokkos::deep_copy(c.first_offset(), off);
  Kokkos::deep_copy(c.state(), state);
  Kokkos::deep_copy(c.normal_force(), fn);
  Kokkos::deep_copy(c.tangential_force(), ft);
  Kokkos::deep_copy(c.rolling_moment(), g);
}

}  // namespace cohdem
