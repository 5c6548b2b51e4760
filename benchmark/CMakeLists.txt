add_executable(sample_mesh sample_mesh.cpp)
target_link_libraries(sample_mesh PRIVATE CGAL::CGAL nld_flags)
