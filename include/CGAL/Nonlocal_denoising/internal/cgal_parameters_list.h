// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one place that mirrors CGAL's internals, and the only one that depends on CGAL's version.
//
// CGAL generates the chainable members of `CGAL::Named_function_parameters` from its list
// <CGAL/STL_Extension/internal/parameters_interface.h>, through macros that the including file
// defines, and offers no hook to add members. This file expands that list with the package's
// three macros, one per way CGAL stores a value:
//   NLD_cgal_value(TAG, NAME): a copy of the value (CGAL 5.5 and 6.x: `CGAL_add_named_parameter`;
//     6.x also `..._with_compatibility` and `CGAL_add_extra_named_parameter_with_compatibility`,
//     the second name of a tag, e.g. `max_iteration_number` for `number_of_iterations_t`);
//   NLD_cgal_cref(TAG, NAME): a `std::reference_wrapper<const K>` (6.x `..._cref_only`);
//   NLD_cgal_ref(TAG, NAME): a `std::reference_wrapper<K>` (6.x `..._ref_only`).
// CGAL 6.x's second list, `mesh_parameters_interface.h` (Mesh_3's special functions such as
// `perturb()`), is not mirrored: those members, called on the package's pack, return CGAL's.
// A CGAL version whose list uses a macro kind not defined here fails to compile at that line of
// CGAL's list; test/test_parameters.cpp chains CGAL's and the package's parameters per version.
//
// No include guard: included once per expansion.

#include <CGAL/version.h>

#define CGAL_add_named_parameter(X, Y, Z) NLD_cgal_value(X, Z)
#if CGAL_VERSION_NR >= 1060000000
#define CGAL_add_named_parameter_with_compatibility(X, Y, Z) NLD_cgal_value(X, Z)
#define CGAL_add_named_parameter_with_compatibility_cref_only(X, Y, Z) NLD_cgal_cref(X, Z)
#define CGAL_add_named_parameter_with_compatibility_ref_only(X, Y, Z) NLD_cgal_ref(X, Z)
#define CGAL_add_extra_named_parameter_with_compatibility(X, Y, Z) NLD_cgal_value(X, Z)
#endif
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#if CGAL_VERSION_NR >= 1060000000
#undef CGAL_add_named_parameter_with_compatibility
#undef CGAL_add_named_parameter_with_compatibility_cref_only
#undef CGAL_add_named_parameter_with_compatibility_ref_only
#undef CGAL_add_extra_named_parameter_with_compatibility
#endif
