#pragma once
// The parameters of the contact law, declared once. Each row is one double member of
// ContactParams:
//   COPIED(member, default_value, scene_key, material_member)   the scene's value as given
//   DERIVED(member, default_value, scene_key)                   computed from the scene's value
// `member` names the ContactParams member and the parameter's `param` line in the golden data
// (tests/golden/contact_law.txt); `default_value` is the member's default, that of a law built
// without a scene (the scene has defaults of its own, docs/SCENES.md); `scene_key` is the scene
// key the value comes from; `material_member` the member of the scene's MaterialSpec
// (host/scene/scene.hpp) that holds it. A DERIVED row is computed by Scene::contact_params() in a
// function of its own, named after the member (host/scene/scene.cpp), so that a row without its
// derivation does not compile. The meaning and unit of each row are in its comment.
//
// Every list of the parameters is an expansion of this table: the members of ContactParams and
// its operator==, which groups the samples of a batch (contact_params.hpp: samples that compare
// equal share the pair kernel's launches with the first one's parameters, so a member the
// comparison missed would silently take the first sample's value), for_each_contact_param (the
// golden data's reader, the tests), the scene's mapping (Scene::contact_params()).
// tests/test_contact_param_table.cpp checks each of them against the table. Plain tokens and
// values only: the table is read by host code compiled by the host compiler alone.

#define COHDEM_CONTACT_PARAMS(COPIED, DERIVED)                                                \
  /* Normal stiffness K_N (force/length). */                                                  \
  COPIED(k_n, 1e5, "material.K_N", k_n)                                                       \
  /* Tangential stiffness K_T (force/length); the scene's default is K_N. */                  \
  DERIVED(k_t, 1e5, "material.K_T")                                                           \
  /* Rolling stiffness K_R (force*length); the scene's default is 1e-4 K_N a^2. */            \
  DERIVED(k_r, 10.0, "material.K_R")                                                          \
  /* Coulomb friction coefficient mu (-). */                                                  \
  COPIED(mu, 0.5, "material.mu", mu)                                                          \
  /* Rolling friction length mu_R (length); 0 disables rolling resistance. */                 \
  COPIED(mu_r, 0.0, "material.mu_R", mu_r)                                                    \
  /* Adhesion force F0 (force); 0 disables adhesion. */                                       \
  COPIED(f0, 1.0, "material.F0", f0)                                                          \
  /* Range D0 of the distant attraction (length). */                                          \
  COPIED(d0, 1e-3, "material.D0", d0)                                                         \
  /* Damping ratio of the normal dashpot (-), from the restitution coefficient e_N. */        \
  DERIVED(zeta, 0.8, "material.e_N")                                                          \
  /* Damping ratio of the optional tangential dashpot (-); 0: the model's law, without it. */ \
  COPIED(zeta_t, 0.0, "material.tangential_damping", tangential_damping)                      \
  /* Damping ratio of the optional rolling dashpot (-); 0: the model's law, without it. */    \
  COPIED(zeta_r, 0.0, "material.rolling_damping", rolling_damping)                            \
  /* Every row ends in a backslash, so that a new last row is one line. */
