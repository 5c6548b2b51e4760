// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The named parameters per CGAL version: CGAL's and the package's chain in either order, every
// value reads back with CGAL's get_parameter(), and such a pack drives CGAL's own functions as
// a pure CGAL pack does. With CGAL 6, also the kinds of CGAL 6's list that CGAL 5.5 lacks (an
// extra name of a tag, cref_only and ref_only members).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "shapes.h"

#include <CGAL/Nonlocal_denoising/internal/interface.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/version.h>

#include <functional>
#include <type_traits>
#include <vector>

using namespace shapes;
namespace params = CGAL::Nonlocal_denoising::parameters;
namespace own = CGAL::Nonlocal_denoising::internal_np;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

template <typename NP, typename Tag>
using Stored = typename std::decay<decltype(get_parameter(std::declval<const NP&>(), std::declval<Tag>()))>::type;

// The two orders of the brief: CGAL's parameter first, the package's first.
static auto cgal_first() { return params::point_map(Point_map()).grid_size(9).normal_map(Normal_map()); }
static auto package_first() { return params::grid_size(9).point_map(Point_map()).normal_map(Normal_map()); }

template <typename NP>
static void check_chain(const NP& np)
{
  // A CGAL pack, which CGAL's functions take.
  STATIC_REQUIRE(std::is_base_of<typename NP::Cgal_pack, NP>::value);
  STATIC_REQUIRE(std::is_same<Stored<NP, CGAL::internal_np::point_t>, Point_map>::value);
  STATIC_REQUIRE(std::is_same<Stored<NP, CGAL::internal_np::normal_t>, Normal_map>::value);
  STATIC_REQUIRE(!is_default_parameter<NP, CGAL::internal_np::point_t>::value);
  STATIC_REQUIRE(!is_default_parameter<NP, CGAL::internal_np::normal_t>::value);
  STATIC_REQUIRE(!is_default_parameter<NP, own::grid_size_t>::value);
  STATIC_REQUIRE(is_default_parameter<NP, own::paper_faithful_t>::value);
  STATIC_REQUIRE(is_default_parameter<NP, CGAL::internal_np::number_of_iterations_t>::value);
  CHECK(get_parameter(np, own::grid_size) == 9);
  // The maps read back work as maps.
  const PN pn(Point(1, 2, 3), Vector(4, 5, 6));
  CHECK(get(get_parameter(np, CGAL::internal_np::point_map), pn) == Point(1, 2, 3));
  CHECK(get(get_parameter(np, CGAL::internal_np::normal_map), pn) == Vector(4, 5, 6));
}

TEST_CASE("CGAL's and the package's parameters chain in both orders and read back with get_parameter")
{
  INFO("CGAL_VERSION_NR " << CGAL_VERSION_NR);
  check_chain(cgal_first());
  check_chain(package_first());

  // A longer chain, alternating, every value read back.
  int calls = 0;
  const std::function<bool(double)> callback = [&calls](double) { return ++calls > 0; };
  const auto np = params::number_of_neighbors(30)
                    .point_map(Point_map())
                    .mean_shift_neighbors(15)
                    .number_of_iterations(4)
                    .grid_cell_size(0.25)
                    .normal_map(Normal_map())
                    .paper_faithful(true)
                    .neighbor_radius(0.5)
                    .grid_rotations(4)
                    .callback(callback)
                    .noise_standard_deviation(0.01)
                    .degree_fitting(3);
  CHECK(get_parameter(np, own::number_of_neighbors) == 30);
  CHECK(get_parameter(np, own::mean_shift_neighbors) == 15);
  CHECK(get_parameter(np, CGAL::internal_np::number_of_iterations) == 4);
  CHECK(get_parameter(np, own::grid_cell_size) == 0.25);
  CHECK(get_parameter(np, own::paper_faithful) == true);
  CHECK(get_parameter(np, CGAL::internal_np::neighbor_radius) == 0.5);
  CHECK(get_parameter(np, own::grid_rotations) == 4);
  CHECK(get_parameter(np, own::noise_standard_deviation) == 0.01);
  CHECK(get_parameter(np, CGAL::internal_np::degree_fitting) == 3);
  get_parameter(np, CGAL::internal_np::callback)(0.5);
  CHECK(calls == 1);

  // The package reads them, and names itself in an error.
  const CGAL::Nonlocal_denoising::internal::Settings s = CGAL::Nonlocal_denoising::internal::read_settings(np);
  CHECK(s.k == 30);
  CHECK(s.k_ms == 15);
  CHECK(s.iterations == 4);
  CHECK(s.cell == 0.25);
  CHECK(s.paper);
  CHECK(s.rotations == 4);
  CHECK(s.sigma == 0.01);
  CHECK(s.clusters); // paper_faithful sums over the mean-shift clusters

  // The clusters: off by default, on when asked, and whenever the whole cluster is the sum.
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  CHECK_FALSE(ndi::read_settings(params::default_values()).clusters);
  CHECK(ndi::read_settings(params::nonlocal_clusters(true)).clusters);
  CHECK_FALSE(ndi::read_settings(params::paper_faithful(true).nonlocal_clusters(false).nonlocal_neighbors(48)).clusters);
  CHECK(ndi::read_settings(params::nonlocal_clusters(false).nonlocal_neighbors(0)).clusters);

  // The package's default pack is CGAL's default pack, extended.
  STATIC_REQUIRE(std::is_base_of<CGAL::parameters::Default_named_parameters, params::Default_named_parameters>::value);
  STATIC_REQUIRE(is_default_parameter<params::Default_named_parameters, CGAL::internal_np::point_t>::value);
  CHECK(get_parameter(params::default_values().grid_size(7), own::grid_size) == 7);
}

// A noisy sphere with zero normals, for CGAL's functions.
static std::vector<PN> noisy_sphere()
{
  std::vector<PN> pts = sphere(2000, 1.);
  add_noise(pts, 0.01, 11);
  for(PN& p : pts) p.second = Vector(0, 0, 0);
  return pts;
}

template <typename NP>
static std::vector<PN> cgal_pipeline(const NP& np)
{
  std::vector<PN> pts = noisy_sphere();
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(pts, 18, np);
  const auto unoriented = CGAL::mst_orient_normals(pts, 12, np);
  CHECK(unoriented == pts.end());
  CGAL::jet_smooth_point_set<CGAL::Sequential_tag>(pts, 18, np);
  CGAL::bilateral_smooth_point_set<CGAL::Sequential_tag>(pts, 18, np.sharpness_angle(25.));
  return pts;
}

TEST_CASE("a pack of the package drives CGAL's own functions as a pure CGAL pack does")
{
  const std::vector<PN> expected =
    cgal_pipeline(CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).degree_fitting(2));
  // The CGAL parameter degree_fitting(2) must reach CGAL through the package's chain: with the
  // default (2) or not given, the results would match anyway, so compare with 3 as well.
  const std::vector<PN> other_degree =
    cgal_pipeline(CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).degree_fitting(3));
  REQUIRE(other_degree != expected);

  CHECK(cgal_pipeline(cgal_first().degree_fitting(2)) == expected);
  CHECK(cgal_pipeline(package_first().degree_fitting(2)) == expected);
  CHECK(cgal_pipeline(params::degree_fitting(3).grid_size(9).point_map(Point_map()).normal_map(Normal_map())) ==
        other_degree);
  // The package's own tags, outputs included, are ignored by CGAL.
  std::vector<double> H;
  CHECK(cgal_pipeline(params::point_map(Point_map()).paper_faithful(true).normal_map(Normal_map()).degree_fitting(3)
                        .mean_curvature_map(CGAL::make_property_map(H))) == other_degree);
}

#if CGAL_VERSION_NR >= 1060000000
struct Not_copyable
{
  int value = 5;
  Not_copyable() = default;
  Not_copyable(const Not_copyable&) = delete;
};

TEST_CASE("CGAL 6: an extra name of a tag, and the cref_only and ref_only members, in the package's chain")
{
  // max_iteration_number is CGAL 6's second name of number_of_iterations_t.
  const auto np = params::grid_size(9).max_iteration_number(2).point_map(Point_map()).normal_map(Normal_map());
  CHECK(get_parameter(np, CGAL::internal_np::number_of_iterations) == 2);
  CHECK(get_parameter(np, own::grid_size) == 9);
  CHECK(CGAL::Nonlocal_denoising::internal::read_settings(np).iterations == 2);
  std::vector<PN> pts = sphere(600, 1.);
  add_noise(pts, 0.02, 3);
  CHECK(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np).number_of_iterations == 2);

  // cref_only (image) stores a std::reference_wrapper<const K>: no copy, the object itself.
  const Not_copyable image;
  const auto with_image = params::point_map(Point_map()).image(image).grid_size(7);
  STATIC_REQUIRE(std::is_same<Stored<decltype(with_image), CGAL::internal_np::image_3_param_t>,
                              std::reference_wrapper<const Not_copyable>>::value);
  CHECK(&CGAL::parameters::get_parameter_reference(with_image, CGAL::internal_np::image_3_param) == &image);
  CHECK(get_parameter(with_image, own::grid_size) == 7);
  const auto image_first = params::image(image).grid_size(7);
  CHECK(&CGAL::parameters::get_parameter_reference(image_first, CGAL::internal_np::image_3_param) == &image);

  // ref_only (weights) stores a std::reference_wrapper<K>: writes reach the caller's object.
  std::vector<double> weights(3, 1.);
  const auto with_weights = params::grid_size(5).weights(weights);
  STATIC_REQUIRE(std::is_same<Stored<decltype(with_weights), CGAL::internal_np::weights_param_t>,
                              std::reference_wrapper<std::vector<double>>>::value);
  CGAL::parameters::get_parameter_reference(with_weights, CGAL::internal_np::weights_param)[1] = 7.;
  CHECK(weights[1] == 7.);
  CHECK(get_parameter(with_weights, own::grid_size) == 5);
}
#endif
