// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the Nonlocal_denoising package.
//
// CGAL 5.5 generates the chainable members of `CGAL::Named_function_parameters`
// from a fixed list and offers no hook to extend it. This header declares a class of
// the package's own, `CGAL::Nonlocal_denoising::Named_function_parameters`, derived
// from CGAL's, that regenerates every member of CGAL's list plus the package's own
// parameters, each returning the extended type. A pack built here is a CGAL pack:
// it passes unchanged into CGAL's functions, which ignore the tags they do not know.
//
//     namespace params = CGAL::Nonlocal_denoising::parameters;
//     CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
//         points, params::point_map(pm).normal_map(nm).number_of_iterations(3).grid_size(9));

#ifndef CGAL_NONLOCAL_DENOISING_PARAMETERS_H
#define CGAL_NONLOCAL_DENOISING_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <functional>

namespace CGAL {
namespace Nonlocal_denoising {

/// Tags of the package's own named parameters (never in CGAL's `internal_np`).
namespace internal_np {
#define NLD_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Nonlocal_denoising/internal/parameters_interface.h>
#undef NLD_add_named_parameter
} // namespace internal_np

/// \ingroup PkgNonlocalDenoisingRef
/// A CGAL named-parameter pack whose chain also knows the package's parameters.
///
/// Built by the functions of `CGAL::Nonlocal_denoising::parameters`, never by hand. It is a
/// `CGAL::Named_function_parameters` (so CGAL's functions take it), and it has one chain
/// member for each of CGAL's named parameters and each of the package's (the list is in
/// `CGAL::Nonlocal_denoising::parameters`), each returning the pack extended by one value:
/// `params::point_map(pm).grid_size(9).paper_faithful(true)`.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_pack;
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : Cgal_pack() {}
  Named_function_parameters(const T& v) : Cgal_pack(v) {}
  Named_function_parameters(const T& v, const Base& b) : Cgal_pack(v, b) {}
  /// \endcond

#define NLD_member(TAG, Z)                                                   \
  template <typename K>                                                      \
  Named_function_parameters<K, TAG, self> Z(const K& k) const                \
  {                                                                          \
    return Named_function_parameters<K, TAG, self>(k, *this);                \
  }
#define NLD_cgal_value(X, Z) NLD_member(CGAL::internal_np::X, Z)
#define NLD_cgal_cref(X, Z)                                                                    \
  template <typename K>                                                                        \
  Named_function_parameters<std::reference_wrapper<const K>, CGAL::internal_np::X, self> Z(const K& k) const \
  {                                                                                            \
    return Named_function_parameters<std::reference_wrapper<const K>, CGAL::internal_np::X, self>(std::cref(k), *this); \
  }
#define NLD_cgal_ref(X, Z)                                                                     \
  template <typename K>                                                                        \
  Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X, self> Z(K& k) const \
  {                                                                                            \
    return Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X, self>(std::ref(k), *this); \
  }
#include <CGAL/Nonlocal_denoising/internal/cgal_parameters_list.h>
#undef NLD_cgal_value
#undef NLD_cgal_cref
#undef NLD_cgal_ref
#define NLD_add_named_parameter(X, Y, Z) NLD_member(internal_np::X, Z)
#include <CGAL/Nonlocal_denoising/internal/parameters_interface.h>
#undef NLD_add_named_parameter
#undef NLD_member
};

/// Free functions that start a chain: `parameters::point_map(pm).grid_size(9)`.
namespace parameters {

/// The type of an empty pack: every parameter takes its default value.
typedef Named_function_parameters<bool, CGAL::internal_np::all_default_t> Default_named_parameters;

/// An empty pack, as `CGAL::parameters::default_values()`; its chain knows the package's parameters.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

#define NLD_free(TAG, Z)                                                     \
  template <typename K>                                                      \
  Named_function_parameters<K, TAG> Z(const K& k)                            \
  {                                                                          \
    return Named_function_parameters<K, TAG>(k);                             \
  }
#define NLD_cgal_value(X, Z) NLD_free(CGAL::internal_np::X, Z)
#define NLD_cgal_cref(X, Z)                                                                    \
  template <typename K>                                                                        \
  Named_function_parameters<std::reference_wrapper<const K>, CGAL::internal_np::X> Z(const K& k) \
  {                                                                                            \
    return Named_function_parameters<std::reference_wrapper<const K>, CGAL::internal_np::X>(std::cref(k)); \
  }
#define NLD_cgal_ref(X, Z)                                                                     \
  template <typename K>                                                                        \
  Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X> Z(K& k)           \
  {                                                                                            \
    return Named_function_parameters<std::reference_wrapper<K>, CGAL::internal_np::X>(std::ref(k)); \
  }
#include <CGAL/Nonlocal_denoising/internal/cgal_parameters_list.h>
#undef NLD_cgal_value
#undef NLD_cgal_cref
#undef NLD_cgal_ref
#define NLD_add_named_parameter(X, Y, Z) NLD_free(internal_np::X, Z)
#include <CGAL/Nonlocal_denoising/internal/parameters_interface.h>
#undef NLD_add_named_parameter
#undef NLD_free

} // namespace parameters
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_PARAMETERS_H
