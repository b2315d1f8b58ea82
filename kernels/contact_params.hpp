#pragma once
// The parameters of the contact law and the state bits of a pair: plain values, without Kokkos,
// so that host code compiled by the host compiler alone (the scene, in the CUDA variant) can
// hold them. The parameters are the rows of contact_param_table.hpp.
#include "contact_param_table.hpp"

namespace cohdem {

struct ContactParams {
#define COHDEM_PARAM_MEMBER(member, default_value, ...) double member = default_value;
  COHDEM_CONTACT_PARAMS(COHDEM_PARAM_MEMBER, COHDEM_PARAM_MEMBER)
#undef COHDEM_PARAM_MEMBER

  // Samples whose laws are equal share the pair kernel's launches (dem_core.hpp), launched with
  // the first one's parameters: the comparison covers every row.
  bool operator==(const ContactParams& o) const {
#define COHDEM_PARAM_EQUAL(member, ...) &&member == o.member
    return true COHDEM_CONTACT_PARAMS(COHDEM_PARAM_EQUAL, COHDEM_PARAM_EQUAL);
#undef COHDEM_PARAM_EQUAL
  }
  bool operator!=(const ContactParams& o) const { return !(*this == o); }
};

// A member declared beside the table would be missed by every expansion of it.
#define COHDEM_PARAM_ONE(...) +1
static_assert(sizeof(ContactParams) == (0 COHDEM_CONTACT_PARAMS(COHDEM_PARAM_ONE, COHDEM_PARAM_ONE)) * sizeof(double),
              "every member of ContactParams is a row of COHDEM_CONTACT_PARAMS");
#undef COHDEM_PARAM_ONE

// One row of the table as a value, for the code that walks the parameters by name.
struct ContactParamRow {
  // The member pointer through an alias, as in Column (field_column.hpp), for nvcc.
  using Member = double ContactParams::*;
  const char* name;       // the member's name, also its name in the golden data
  const char* scene_key;  // the scene key its value comes from
  bool derived;           // computed from that key's value rather than copied
  Member value;
};

// Calls fn(ContactParamRow) for each row, in the table's order.
template <class Fn>
void for_each_contact_param(Fn&& fn) {
#define COHDEM_PARAM_COPIED(member, default_value, scene_key, ...) \
  fn(ContactParamRow{#member, scene_key, false, &ContactParams::member});
#define COHDEM_PARAM_DERIVED(member, default_value, scene_key) \
  fn(ContactParamRow{#member, scene_key, true, &ContactParams::member});
  COHDEM_CONTACT_PARAMS(COHDEM_PARAM_COPIED, COHDEM_PARAM_DERIVED)
#undef COHDEM_PARAM_COPIED
#undef COHDEM_PARAM_DERIVED
}

// Contact state bits stored per pair.
enum ContactState : unsigned char {
  kNoInteraction = 0,
  kDistant = 1,       // 0 <= h < D0: adhesion only
  kContact = 2,       // h < 0
  kSliding = 4,       // |F_T| at mu F_N^e
  kRollingLimit = 8,  // |Gamma| at mu_R F_N^e
};

}  // namespace cohdem
