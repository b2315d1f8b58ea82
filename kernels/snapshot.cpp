#include "snapshot.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "contact_law.hpp"

namespace cohdem {
namespace {

template <class View>
auto host_of(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

// Calls f(view, columns) for each row of disk_fields.hpp: the device array and the snapshot
// members it holds, an std::array of one (scalar row) or of x and y (vector row).
template <class F>
void for_each_disk_array(const Particles& p, F&& f) {
  using S = ParticleSnapshot;
  // The arrays' types are spelled out: nvcc's front end garbles their deduction from the
  // member pointers.
#define COHDEM_DISK_SCALAR(accessor, T, column, unit, flags) \
  f(p.accessor(), std::array<Column<S, T>::Member, 1>{&S::column});
#define COHDEM_DISK_VECTOR(accessor, T, column_x, column_y, unit, flags) \
  f(p.accessor(), std::array<Column<S, T>::Member, 2>{&S::column_x, &S::column_y});
  COHDEM_DISK_FIELDS(COHDEM_DISK_SCALAR, COHDEM_DISK_VECTOR)
#undef COHDEM_DISK_SCALAR
#undef COHDEM_DISK_VECTOR
}

// Calls f(view, column) for each row of pair_fields.hpp: the device array and its snapshot member.
template <class F>
void for_each_pair_array(const Contacts& c, F&& f) {
#define COHDEM_PAIR_ARRAY(accessor, T, column, unit, flags) f(c.accessor(), &ContactSnapshot::column);
  COHDEM_PAIR_FIELDS(COHDEM_PAIR_ARRAY)
#undef COHDEM_PAIR_ARRAY
}

// Component c of disk k in a View of one value per disk (rank 1) or of one per axis (rank 2).
template <class View>
auto& element(const View& v, int k, std::size_t c) {
  if constexpr (int(View::rank) == 1) {
    return v(k);
  } else {
    return v(k, c);
  }
}

// Refuses a snapshot (built by hand) with a column of another length than the first: the copies
// would read past its end.
template <class Snapshot>
void require_equal_columns(const Snapshot& s, const char* what) {
  const std::size_t n = s.size();
  Snapshot::for_each_column([&](const auto& column) {
    const std::size_t m = (s.*column.values).size();
    if (m != n)
      throw std::invalid_argument(std::string("copy_to_device: ") + what + " column " + column.name + " holds " +
                                  std::to_string(m) + " values, not " + std::to_string(n));
  });
}

}  // namespace

void ParticleSnapshot::resize(int n) {
  for_each_column([&](const auto& column) { (this->*column.values).assign(n, {}); });
}

int ContactSnapshot::add_pair(int first, int second, unsigned char bits) {
  for_each_column([&](const auto& column) { (this->*column.values).emplace_back(); });
  const int k = size() - 1;
  i[k] = first;
  j[k] = second;
  state[k] = bits;
  return k;
}

ParticleSnapshot copy_to_host(const Particles& p) {
  ParticleSnapshot out;
  const int n = p.size();
  out.resize(n);
  for_each_disk_array(p, [&](const auto& view, const auto& columns) {
    const auto host = host_of(view);
    for (std::size_t c = 0; c < columns.size(); ++c)
      for (int k = 0; k < n; ++k) (out.*columns[c])[k] = element(host, k, c);
  });
  return out;
}

void copy_to_device(const ParticleSnapshot& in, Particles& p) {
  require_equal_columns(in, "particle");
  const int n = in.size();
  if (p.size() != n) p.resize(n);
  for_each_disk_array(p, [&](const auto& view, const auto& columns) {
    const auto host = Kokkos::create_mirror_view(view);
    for (std::size_t c = 0; c < columns.size(); ++c)
      for (int k = 0; k < n; ++k) element(host, k, c) = (in.*columns[c])[k];
    Kokkos::deep_copy(view, host);
  });
  pack_kinematics(p);
}

ContactSnapshot copy_to_host(const Contacts& c) {
  const auto state = host_of(c.state());
  std::vector<int> interacting;
  for (int p = 0; p < c.size(); ++p)
    if (state(p) != kNoInteraction) interacting.push_back(p);
  ContactSnapshot out;
  for_each_pair_array(c, [&](const auto& view, auto column) {
    const auto host = host_of(view);
    auto& values = out.*column;
    values.reserve(interacting.size());
    for (int p : interacting) values.push_back(host(p));
  });
  return out;
}

void copy_to_device(const ContactSnapshot& in, int n_particles, Contacts& c) {
  require_equal_columns(in, "contact");
  const int n_pairs = in.size();
  c.allocate(n_particles, n_pairs);
  auto off = Kokkos::create_mirror_view(c.first_offset());
  int row = 0;
  for (int p = 0; p < n_pairs; ++p) {
    if (in.i[p] < 0 || in.j[p] >= n_particles || in.i[p] >= in.j[p] ||
        (p > 0 && (in.i[p] < in.i[p - 1] || (in.i[p] == in.i[p - 1] && in.j[p] <= in.j[p - 1])))) {
      throw std::runtime_error("contact list is not a sorted list of pairs i < j of existing disks");
    }
    while (row <= in.i[p]) off(row++) = p;
  }
  while (row <= n_particles) off(row++) = n_pairs;
  Kokkos::deep_copy(c.first_offset(), off);
  for_each_pair_array(c, [&](const auto& view, auto column) {
    const auto host = Kokkos::create_mirror_view(view);
    const auto& values = in.*column;
    for (int p = 0; p < n_pairs; ++p) host(p) = values[p];
    Kokkos::deep_copy(view, host);
  });
}

}  // namespace cohdem
