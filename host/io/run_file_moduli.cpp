// The moduli group of a state in the run file (docs/FILE_FORMAT.md): /states/NNNNN/moduli.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/io/file_errors.hpp"
#include "host/io/run_file.hpp"
#include "host/io/run_file_hdf5.hpp"

namespace cohdem {

using namespace run_file_detail;

namespace {

constexpr const char* kGroup = "moduli";

using Scalar = double ModuliResult::*;
constexpr std::pair<const char*, Scalar> kScalars[] = {{"C11", &ModuliResult::c11},
                                                       {"C22", &ModuliResult::c22},
                                                       {"C12", &ModuliResult::c12},
                                                       {"B", &ModuliResult::bulk},
                                                       {"G", &ModuliResult::shear},
                                                       {"B_voigt", &ModuliResult::bulk_voigt},
                                                       {"G_voigt", &ModuliResult::shear_voigt},
                                                       {"B_reuss", &ModuliResult::bulk_reuss},
                                                       {"Z2", &ModuliResult::z2},
                                                       {"energy_fraction_95", &ModuliResult::energy_fraction_95},
                                                       {"smallest_pivot_ratio", &ModuliResult::smallest_pivot_ratio},
                                                       {"assembly_seconds", &ModuliResult::assembly_seconds},
                                                       {"factorization_seconds", &ModuliResult::factorization_seconds},
                                                       {"solve_seconds", &ModuliResult::solve_seconds}};

// The shear entries of the stiffness tensor: absent from files written before the cell could
// shear, read as 0 there.
constexpr std::pair<const char*, Scalar> kShearScalars[] = {
    {"C66", &ModuliResult::c66}, {"C16", &ModuliResult::c16}, {"C26", &ModuliResult::c26}};

using Flag = bool ModuliResult::*;
constexpr std::pair<const char*, Flag> kFlags[] = {
    {"stable", &ModuliResult::stable}, {"elastic", &ModuliResult::elastic}, {"geometric", &ModuliResult::geometric}};

using Count = int ModuliResult::*;
constexpr std::pair<const char*, Count> kCounts[] = {{"failed_column", &ModuliResult::failed_column},
                                                     {"bonds", &ModuliResult::bonds},
                                                     {"rattlers", &ModuliResult::rattlers},
                                                     {"dofs", &ModuliResult::dofs}};

using Increments = std::vector<double> ModuliResult::*;
constexpr std::pair<const char*, Increments> kIncrements[] = {{"dF_N", &ModuliResult::dfn},
                                                              {"dF_T", &ModuliResult::dft},
                                                              {"dGamma", &ModuliResult::dgamma},
                                                              {"energy", &ModuliResult::energy}};

// The number of interacting pairs of the state, which the moduli's pair indices refer to.
int contact_count(const Io& io, hid_t state) {
  Handle contacts = open_group(io, state, "contacts");
  Handle i = io.check_read(H5Dopen2(contacts, "i", H5P_DEFAULT), H5Dclose, "opening dataset contacts/i");
  return int(length_of(io, i, "i"));
}

// The first problem of stored moduli that would send a reader out of its arrays, or "".
std::string moduli_problem(const ModuliResult& m, int contacts) {
  for (const auto& [name, indices] :
       {std::pair<const char*, const std::vector<int>*>{"pairs", &m.pairs}, {"threshold_pairs", &m.threshold_pairs}})
    for (std::size_t k = 0; k < indices->size(); ++k)
      if ((*indices)[k] < 0 || (*indices)[k] >= contacts)
        return std::string(name) + "[" + std::to_string(k) + "] = " + std::to_string((*indices)[k]) +
               " is outside [0, " + std::to_string(contacts) + ")";
  for (const auto& [name, member] : kIncrements) {
    const std::vector<double>& values = m.*member;
    if (values.size() != m.pairs.size())
      return std::string(name) + " holds " + std::to_string(values.size()) + " values and pairs " +
             std::to_string(m.pairs.size());
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!std::isfinite(values[k])) return std::string(name) + "[" + std::to_string(k) + "] is not finite";
  }
  return {};
}

}  // namespace

void run_file_detail::write_moduli_group(const Io& io, hid_t state, const ModuliResult& m) {
  if (H5Lexists(state, kGroup, H5P_DEFAULT) > 0) io.check(H5Ldelete(state, kGroup, H5P_DEFAULT), "replacing moduli");
  Handle g = create_group(io, state, kGroup);
  for (const auto& [name, member] : kScalars) write_attr(io, g, name, &(m.*member));
  for (const auto& [name, member] : kShearScalars) write_attr(io, g, name, &(m.*member));
  for (const auto& [name, member] : kFlags) {
    const int value = m.*member;
    write_attr(io, g, name, &value);
  }
  for (const auto& [name, member] : kCounts) write_attr(io, g, name, &(m.*member));
  write_attr(io, g, "failed_dof", m.failed_dof);
  write_attr(io, g, "compliance", &m.compliance[0][0], {2, 2});
  const double memory = double(m.factor_memory);
  write_attr(io, g, "factor_memory_bytes", &memory);
  write_array(io, g, "threshold_pairs", m.threshold_pairs);
  write_array(io, g, "pairs", m.pairs);
  for (const auto& [name, member] : kIncrements) write_array(io, g, name, m.*member);
}

void RunFile::write_moduli(const std::string& path, const std::vector<std::pair<int, ModuliResult>>& moduli) {
  std::vector<int> states;
  for (const auto& entry : moduli) states.push_back(entry.first);
  std::size_t next = 0;  // states are edited in the order given
  edit_run(path, "writing moduli", states,
           [&](const Io& io, hid_t state, int) { write_moduli_group(io, state, moduli[next++].second); });
}

bool RunFile::has_moduli(const std::string& path, int index) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  Handle state = open_state(io, file, index);
  return H5Lexists(state, kGroup, H5P_DEFAULT) > 0;
}

ModuliResult RunFile::read_moduli(const std::string& path, int index) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  Handle state = open_state(io, file, index);
  if (H5Lexists(state, kGroup, H5P_DEFAULT) <= 0)
    throw InputFileError(path + ": state " + std::to_string(index) + " has no moduli (run `cohdem moduli` on it)");
  Handle g = open_group(io, state, kGroup);
  ModuliResult m;
  for (const auto& [name, member] : kScalars) m.*member = read_attr<double>(io, g, name);
  for (const auto& [name, member] : kShearScalars)
    if (H5Aexists(g, name) > 0) m.*member = read_attr<double>(io, g, name);
  for (const auto& [name, member] : kFlags) m.*member = read_attr<int>(io, g, name) != 0;
  for (const auto& [name, member] : kCounts) m.*member = read_attr<int>(io, g, name);
  m.failed_dof = read_string_attr(io, g, "failed_dof");
  read_attr(io, g, "compliance", &m.compliance[0][0], 4);
  m.factor_memory = std::size_t(read_attr<double>(io, g, "factor_memory_bytes"));
  m.threshold_pairs = read_array<int>(io, g, "threshold_pairs");
  m.pairs = read_array<int>(io, g, "pairs");
  for (const auto& [name, member] : kIncrements) m.*member = read_array<double>(io, g, name);
  if (const std::string problem = moduli_problem(m, contact_count(io, state)); !problem.empty())
    unreadable(path, "state " + state_name(index) + " is damaged: moduli/" + problem);
  return m;
}

}  // namespace cohdem
