find_package(Catch2 2 REQUIRED)
include(Catch)

foreach(name test_stages test_nonlocal_denoise_point_set)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Nonlocal_denoising Catch2::Catch2 nld_flags)
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endforeach()
