#pragma once
// The one place where the runtime physics features of a scene become template arguments.
#include <type_traits>
#include <utility>

#include "contact_law.hpp"

namespace cohdem {

struct Features {
  bool adhesion = true;
  bool rolling = false;
  static Features of(const ContactParams& p) { return {p.f0 > 0.0, p.mu_r > 0.0}; }
};

// Calls fn(ContactLaw<A, R>{p}) with A and R fixed at compile time from the parameters.
template <class Fn>
decltype(auto) with_contact_law(const ContactParams& p, Fn&& fn) {
  const Features f = Features::of(p);
  if (f.adhesion && f.rolling) return fn(ContactLaw<true, true>{p});
  if (f.adhesion) return fn(ContactLaw<true, false>{p});
  if (f.rolling) return fn(ContactLaw<false, true>{p});
  return fn(ContactLaw<false, false>{p});
}

}  // namespace cohdem
