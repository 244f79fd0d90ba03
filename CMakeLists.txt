cmake_minimum_required(VERSION 3.25)
project(rbsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# librbsim.so and its FEM plugin librbsim_fem.so side by side (the plugin is looked up next to the library).
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RBSIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(RBSIM_BUILD_TESTS "Build the tests" ON)
option(RBSIM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(RBSIM_FUZZ "Build the libFuzzer target tests/fuzz (clang; preset fuzz)" OFF)
set(RBSIM_PYTHON "/usr/bin/python3" CACHE FILEPATH "Debian's python3 (with numpy/scipy) for reference scripts")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED) # header-only: Boost.Math's Brent maximisation (losses/whole_bearing.cpp)
find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)
include(${DEAL_II_TARGET_CONFIG}) # the imported targets deal.ii (release) and deal.ii.g with their dependencies
find_library(GMSH_LIBRARY gmsh REQUIRED)

add_library(rbsim_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation at -O3
# (GCC bug 105651), not in rbsim code.
target_compile_options(rbsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                                $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                                                $<$<BOOL:${RBSIM_WARNINGS_AS_ERRORS}>:-Werror>)

# Databases in data/ are compiled in.
set(RBSIM_DATA_FILES ${CMAKE_SOURCE_DIR}/data/materials.toml ${CMAKE_SOURCE_DIR}/data/lubricants.toml
                     ${CMAKE_SOURCE_DIR}/data/palmgren.toml ${CMAKE_SOURCE_DIR}/data/skf_friction.toml
                     ${CMAKE_SOURCE_DIR}/data/iso281.toml ${CMAKE_SOURCE_DIR}/data/catalogue.toml
                     ${CMAKE_SOURCE_DIR}/data/fits.toml)
set(RBSIM_EMBEDDED ${CMAKE_BINARY_DIR}/generated/embedded_data.cpp)
add_custom_command(
  OUTPUT ${RBSIM_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${RBSIM_DATA_FILES}" -DOUTPUT=${RBSIM_EMBEDDED} -P
          ${CMAKE_SOURCE_DIR}/cmake/embed_data.cmake
  DEPENDS ${RBSIM_DATA_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_data.cmake
  COMMENT "Embedding data/*.toml" VERBATIM)
file(GLOB RBSIM_EXAMPLE_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.toml ${CMAKE_SOURCE_DIR}/examples/*.csv)
set(RBSIM_EMBEDDED_EXAMPLES ${CMAKE_BINARY_DIR}/generated/embedded_examples.cpp)
add_custom_command(
  OUTPUT ${RBSIM_EMBEDDED_EXAMPLES}
  COMMAND ${CMAKE_COMMAND} "-DINPUTS=${RBSIM_EXAMPLE_FILES}" -DOUTPUT=${RBSIM_EMBEDDED_EXAMPLES} -P
          ${CMAKE_SOURCE_DIR}/cmake/embed_examples.cmake
  DEPENDS ${RBSIM_EXAMPLE_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_examples.cmake
  COMMENT "Embedding examples/*.toml" VERBATIM)

add_library(rbsim SHARED
  src/rbsim/core/units.cpp
  src/rbsim/core/table_reader.cpp
  src/rbsim/core/newton.cpp
  src/rbsim/core/database.cpp
  src/rbsim/core/progress.cpp
  src/rbsim/core/text_file.cpp
  src/rbsim/core/workers.cpp
  src/rbsim/core/adaptive_table.cpp
  src/rbsim/materials/material.cpp
  src/rbsim/lubricant/lubricant.cpp
  src/rbsim/geometry/bearing_geometry.cpp
  src/rbsim/contact/hertz_point.cpp
  src/rbsim/contact/hertz_line.cpp
  src/rbsim/ehl/film.cpp
  src/rbsim/mechanics/kinematics.cpp
  src/rbsim/mechanics/contact_report.cpp
  src/rbsim/mechanics/ball_bearing.cpp
  src/rbsim/mechanics/roller_bearing.cpp
  src/rbsim/mechanics/ring_equilibrium.cpp
  src/rbsim/mechanics/quasi_static.cpp
  src/rbsim/traction/elastic_limit.cpp
  src/rbsim/traction/traction.cpp
  src/rbsim/traction/dowson.cpp
  src/rbsim/losses/loss_report.cpp
  src/rbsim/losses/heat_placement.cpp
  src/rbsim/losses/loss_context.cpp
  src/rbsim/losses/static_capacity.cpp
  src/rbsim/life/iso_tables.cpp
  src/rbsim/life/ratings.cpp
  src/rbsim/life/equivalent_load.cpp
  src/rbsim/life/life_modification.cpp
  src/rbsim/life/reference_life.cpp
  src/rbsim/life/life.cpp
  src/rbsim/catalogue/catalogue.cpp
  src/rbsim/mechanics/fits.cpp
  src/rbsim/losses/whole_bearing.cpp
  src/rbsim/losses/local_models.cpp
  src/rbsim/losses/harris_six.cpp
  src/rbsim/losses/losses.cpp
  src/rbsim/thermal/network.cpp
  src/rbsim/thermal/transient.cpp
  src/rbsim/thermal/p1_network.cpp
  src/rbsim/thermal/correlations.cpp
  src/rbsim/thermal/surface_convection.cpp
  src/rbsim/thermal/bearing_network.cpp
  src/rbsim/thermal/p1_resistances.cpp
  src/rbsim/dynamics/stiff_integrator.cpp
  src/rbsim/dynamics/needle_dynamics.cpp
  src/rbsim/dynamics/ball_dynamics.cpp
  src/rbsim/contact/film_series_contact.cpp
  src/rbsim/slip/load_zone.cpp
  src/rbsim/slip/shaft_loads.cpp
  src/rbsim/slip/cage_friction.cpp
  src/rbsim/slip/crb_slip.cpp
  src/rbsim/io/slip_section.cpp
  src/rbsim/io/dynamics_section.cpp
  src/rbsim/io/fem_section.cpp
  src/rbsim/fem/resource_estimate.cpp
  src/rbsim/app/fem_stage.cpp
  src/rbsim/app/dynamics_run.cpp
  src/rbsim/app/ball_dynamics_run.cpp
  src/rbsim/io/toml_edit.cpp
  src/rbsim/io/study.cpp
  src/rbsim/io/slip_series.cpp
  src/rbsim/app/slip_run.cpp
  src/rbsim/coupling/coupling.cpp
  src/rbsim/io/case_loader.cpp
  src/rbsim/io/result_writer.cpp
  src/rbsim/io/life_output.cpp
  src/rbsim/io/ball_dynamics_output.cpp
  src/rbsim/io/dynamics_json.cpp
  src/rbsim/app/pipeline.cpp
  src/rbsim/io/sweep.cpp
  src/rbsim/io/scalar_outputs.cpp
  src/rbsim/io/case_json.cpp
  src/rbsim/io/case_run.cpp
  src/rbsim/io/examples.cpp
  src/rbsim/io/inputs_output.cpp
  src/rbsim/io/operating_bounds.cpp
  src/rbsim/io/result_folder.cpp
  src/rbsim/io/sweep_journal.cpp
  src/rbsim/io/sweep_outputs.cpp
  ${RBSIM_EMBEDDED}
  ${RBSIM_EMBEDDED_EXAMPLES})
add_library(rbsim::rbsim ALIAS rbsim)
# Installed executables and the Python module find librbsim.so in ../lib.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
target_compile_definitions(rbsim PUBLIC RBSIM_VERSION="${PROJECT_VERSION}")
target_include_directories(rbsim PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
target_compile_features(rbsim PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
# SUNDIALS is public: core/sundials.hpp (the RAII wrappers) is used by the dynamics tests as well.
target_link_libraries(rbsim PUBLIC Threads::Threads Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                                   SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
                                   SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixsparse_shared
                                   SUNDIALS::sunlinsolklu_shared PRIVATE fmt::fmt Boost::headers ${CMAKE_DL_LIBS} rbsim_warnings)

# Finite elements (docs/theory/fem.md) on deal.II 9.4 and Gmsh, in the plugin librbsim_fem.so that librbsim opens on
# the first FEM stage (app/fem_stage.hpp): deal.II pulls in ~200 shared libraries (0.5 s and 150 MB at start-up), which
# no other run should pay. Only the fem sources see deal.II's headers (as system headers, slow to compile); the rest
# of rbsim uses plain data (fem/heat_problem.hpp).
set(RBSIM_FEM_SOURCES src/rbsim/fem/mesh.cpp src/rbsim/fem/gmsh_mesh.cpp src/rbsim/fem/heat_solver.cpp src/rbsim/fem/gmsh_geometry.cpp
    src/rbsim/fem/rig_geometry.cpp src/rbsim/fem/mesh_extrusion.cpp)
add_library(rbsim_fem SHARED ${RBSIM_FEM_SOURCES} src/rbsim/app/fem_run.cpp src/rbsim/app/fem_rig_run.cpp
            src/rbsim/app/fem_boundaries.cpp src/rbsim/app/fem_stage_entry.cpp)
set_target_properties(rbsim_fem PROPERTIES INSTALL_RPATH "$ORIGIN")
set(RBSIM_DEAL_II_SYSTEM_INCLUDES "")
foreach(dir IN LISTS DEAL_II_INCLUDE_DIRS)
  if(NOT dir STREQUAL "/usr/include") # an -isystem /usr/include breaks libstdc++'s #include_next
    list(APPEND RBSIM_DEAL_II_SYSTEM_INCLUDES "-isystem${dir}")
  endif()
endforeach()
set_source_files_properties(${RBSIM_FEM_SOURCES} PROPERTIES COMPILE_OPTIONS "${RBSIM_DEAL_II_SYSTEM_INCLUDES}")
target_link_libraries(rbsim_fem PUBLIC rbsim PRIVATE ${DEAL_II_TARGET_RELEASE} ${GMSH_LIBRARY} fmt::fmt rbsim_warnings)

add_executable(rbsim_cli apps/rbsim/main.cpp apps/rbsim/progress_line.cpp)
set_target_properties(rbsim_cli PROPERTIES OUTPUT_NAME rbsim)
target_link_libraries(rbsim_cli PRIVATE rbsim CLI11::CLI11 fmt::fmt rbsim_warnings)
add_dependencies(rbsim_cli rbsim_fem) # opened at run time, not linked
target_compile_definitions(rbsim_cli PRIVATE RBSIM_PYTHON_EXECUTABLE="${RBSIM_PYTHON}")

install(TARGETS rbsim rbsim_cli rbsim_warnings EXPORT rbsimTargets RUNTIME DESTINATION bin LIBRARY DESTINATION lib
        ARCHIVE DESTINATION lib)
install(TARGETS rbsim_fem LIBRARY DESTINATION lib)
install(DIRECTORY src/rbsim DESTINATION include FILES_MATCHING PATTERN "*.hpp")
install(EXPORT rbsimTargets NAMESPACE rbsim:: DESTINATION lib/cmake/rbsim)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/rbsimConfig.cmake.in ${CMAKE_BINARY_DIR}/rbsimConfig.cmake
                              INSTALL_DESTINATION lib/cmake/rbsim)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/rbsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/rbsimConfig.cmake ${CMAKE_BINARY_DIR}/rbsimConfigVersion.cmake
        DESTINATION lib/cmake/rbsim)

option(RBSIM_BUILD_PYTHON "Build the Python package (pybind11, Debian's pybind11-dev)" ON)
if(RBSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RBSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RBSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
