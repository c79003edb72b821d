cmake_minimum_required(VERSION 3.25)
project(hydrolink VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HYDROLINK_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
option(HYDROLINK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HYDROLINK_TESTS "Build the tests" ON)
option(HYDROLINK_BENCH "Build the benchmarks" ON)
option(HYDROLINK_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments the core)" OFF)
option(HYDROLINK_PYTHON "Build the Python module in build/python/ (pybind11, NumPy)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(sdformat12 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(tinyxml2 REQUIRED)  # checks COLLADA files before ign-common reads them
find_package(console_bridge REQUIRED)  # urdfdom logs through it while sdformat loads a world
find_package(ignition-common4 REQUIRED COMPONENTS graphics)
find_package(ignition-physics5 REQUIRED COMPONENTS sdf mesh)
find_package(ignition-plugin1 REQUIRED COMPONENTS loader)
find_package(DART 6.12 REQUIRED COMPONENTS dart CONFIG)
find_package(ignition-transport11 REQUIRED)
find_package(ignition-msgs8 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# Nothing reads errno after a maths call; without the errno path sqrt is one instruction and
# loops over pair distances vectorise. Results are unchanged.
add_compile_options(-fno-math-errno)
# Eigen's alignment is part of its ABI, and libdart (built for generic x86-64) has 16 bytes.
# Eigen code compiled here with -march=native would otherwise assume 32 or 64 (AVX, AVX-512)
# of matrices DART allocates, and libdart calls such code: an Eigen template that hydrolink
# instantiates too resolves to hydrolink's copy. That crashed (a misaligned AVX-512 load in the
# transform product behind BodyNode::addExtForce), and UBSan stopped on it.
add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16)
if(HYDROLINK_NATIVE)
  add_compile_options(-march=native)
endif()
if(HYDROLINK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(hydrolink_core STATIC
  src/hydrolink/parameter.cpp
  src/hydrolink/scene/load_world.cpp
  src/hydrolink/scene/particle_budget.cpp
  src/hydrolink/scene/sdf_element.cpp
  src/hydrolink/scene/mesh_file.cpp
  src/hydrolink/scene/shape_geometry.cpp
  src/hydrolink/scene/fluid_flow.cpp
  src/hydrolink/scene/fluid_shape.cpp
  src/hydrolink/scene/solid.cpp
  src/hydrolink/boundary/sampling.cpp
  src/hydrolink/boundary/mesh_shape.cpp
  src/hydrolink/boundary/static_boundary.cpp
  src/hydrolink/boundary/wall_friction.cpp
  src/hydrolink/boundary/wall_offset.cpp
  src/hydrolink/boundary/shape_mesh.cpp
  src/hydrolink/boundary/moving_boundary.cpp
  src/hydrolink/boundary/solid_boundary.cpp
  src/hydrolink/boundary/solid_contact.cpp
  src/hydrolink/boundary/boundary_set.cpp
  src/hydrolink/rigid/factory.cpp
  src/hydrolink/rigid/gz/compiled_sdf.cpp
  src/hydrolink/rigid/gz/gz_world.cpp
  src/hydrolink/coupling/emitters_and_sinks.cpp
  src/hydrolink/coupling/exchange.cpp
  src/hydrolink/coupling/solid_carriage.cpp
  src/hydrolink/control/joint_inertia.cpp
  src/hydrolink/control/joint_plugin.cpp
  src/hydrolink/control/joint_trajectory.cpp
  src/hydrolink/control/joint_velocity.cpp
  src/hydrolink/control/trajectory.cpp
  src/hydrolink/control/travelling_wave.cpp
  src/hydrolink/control/controllers.cpp
  src/hydrolink/sph/emitter.cpp
  src/hydrolink/sph/particles.cpp
  src/hydrolink/sph/cell_grid.cpp
  src/hydrolink/sph/neighbors.cpp
  src/hydrolink/sph/density.cpp
  src/hydrolink/sph/model.cpp
  src/hydrolink/sph/stage.cpp
  src/hydrolink/sph/forces/registry.cpp
  src/hydrolink/sph/forces/implicit_viscosity.cpp
  src/hydrolink/sph/forces/isotropic_weights.cpp
  src/hydrolink/sph/forces/viscosity.cpp
  src/hydrolink/sph/forces/air_drag.cpp
  src/hydrolink/sph/forces/surface_tension.cpp
  src/hydrolink/sph/forces/vorticity.cpp
  src/hydrolink/sph/forces/xsph.cpp
  src/hydrolink/sph/solvers/registry.cpp
  src/hydrolink/sph/solvers/pressure_solver.cpp
  src/hydrolink/sph/solvers/dfsph.cpp
  src/hydrolink/sph/solvers/wcsph.cpp
  src/hydrolink/sph/solvers/iisph.cpp
  src/hydrolink/sph/time_step.cpp
  src/hydrolink/sph/simulation.cpp
  src/hydrolink/sph/elastic/reference.cpp
  src/hydrolink/sph/elastic/elastic_solids.cpp
  src/hydrolink/sph/elastic/solid_pairs.cpp
  src/hydrolink/driver/build.cpp
  src/hydrolink/driver/run.cpp
  src/hydrolink/driver/session.cpp
  src/hydrolink/driver/progress.cpp
  src/hydrolink/driver/snapshot.cpp
  src/hydrolink/io/frame_writer.cpp
  src/hydrolink/driver/checkpoint.cpp
  src/hydrolink/driver/divergence_watch.cpp
  src/hydrolink/io/vtk.cpp
  src/hydrolink/io/vtk_read.cpp
  src/hydrolink/io/bgeo.cpp
  src/hydrolink/io/bodies_vtk.cpp
  src/hydrolink/io/body_surfaces.cpp
  src/hydrolink/io/frames.cpp
  src/hydrolink/io/csv_file.cpp
  src/hydrolink/io/frames_csv.cpp
  src/hydrolink/io/bodies_csv.cpp
  src/hydrolink/io/solids_csv.cpp
  src/hydrolink/io/joints_csv.cpp
  src/hydrolink/io/file_series.cpp
  src/hydrolink/io/atomic_file.cpp
  src/hydrolink/transport/publisher.cpp
)
target_include_directories(hydrolink_core PUBLIC src)
target_link_libraries(hydrolink_core PUBLIC ignition-common4::ignition-common4-graphics)
target_link_libraries(hydrolink_core PRIVATE tinyxml2::tinyxml2 console_bridge::console_bridge)
target_link_libraries(hydrolink_core PUBLIC Eigen3::Eigen sdformat12::sdformat12 OpenMP::OpenMP_CXX
  nlohmann_json::nlohmann_json fmt::fmt ignition-physics5::ignition-physics5-sdf
  ignition-physics5::ignition-physics5-mesh ignition-plugin1::loader dart)
target_link_libraries(hydrolink_core PUBLIC ignition-transport11::ignition-transport11
  ignition-msgs8::ignition-msgs8)

# `hydrolink render` (src/hydrolink/render/): pictures and videos of a run's output, drawn on
# the CPU; cairo for the overlay text and the PNG files, ffmpeg (run as a program) for MP4.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(hydrolink_render STATIC
  src/hydrolink/render/camera.cpp
  src/hydrolink/render/canvas.cpp
  src/hydrolink/render/colors.cpp
  src/hydrolink/render/picture.cpp
  src/hydrolink/render/frame.cpp
  src/hydrolink/render/video.cpp
  src/hydrolink/render/render_run.cpp
)
target_link_libraries(hydrolink_render PUBLIC hydrolink_core PkgConfig::CAIRO)

# `hydrolink view` (src/hydrolink/view/): the browser viewer's server (civetweb); its page is
# web/, with three.js from npm (web/node_modules, installed by scripts/setup.sh).
# Debian's civetweb CMake package also names /usr/bin/civetweb, which only the separate civetweb
# program package installs; so the library is found directly.
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
add_library(hydrolink_view STATIC
  src/hydrolink/view/http_server.cpp
  src/hydrolink/view/broadcast.cpp
  src/hydrolink/view/live_view.cpp
  src/hydrolink/view/frame_message.cpp
  src/hydrolink/view/replay.cpp
)
target_include_directories(hydrolink_view PRIVATE ${CIVETWEB_INCLUDE_DIR})
target_link_libraries(hydrolink_view PUBLIC hydrolink_core PRIVATE ${CIVETWEB_LIBRARY})

add_executable(hydrolink app/main.cpp app/info.cpp app/parameters.cpp app/render.cpp app/view.cpp)
target_link_libraries(hydrolink PRIVATE hydrolink_render hydrolink_view CLI11::CLI11)
target_compile_definitions(hydrolink PRIVATE HYDROLINK_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
set_target_properties(hydrolink PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python module (python/, docs/python.md): build/python/hydrolink/, for Debian's
# /usr/bin/python3 unless Python_EXECUTABLE says otherwise. Not with the sanitizers, whose
# runtime a Python interpreter does not load.
if(HYDROLINK_PYTHON AND NOT HYDROLINK_SANITIZE AND NOT HYDROLINK_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
  set_target_properties(hydrolink_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # NO_EXTRAS: no link-time optimisation, which would double the module's link time.
  pybind11_add_module(hydrolink_python MODULE NO_EXTRAS python/core.cpp)
  target_link_libraries(hydrolink_python PRIVATE hydrolink_core)
  set(_python_package ${CMAKE_BINARY_DIR}/python/hydrolink)
  set_target_properties(hydrolink_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${_python_package})
  file(GLOB _python_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/hydrolink/*)
  foreach(_source IN LISTS _python_sources)
    get_filename_component(_name ${_source} NAME)
    configure_file(${_source} ${_python_package}/${_name} COPYONLY)
  endforeach()
  configure_file(python/_paths.py.in ${_python_package}/_paths.py @ONLY)
endif()

if(HYDROLINK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDROLINK_BENCH AND NOT HYDROLINK_SANITIZE)
  add_subdirectory(bench)
endif()

# libFuzzer targets (fuzz/): the core and everything linking it built with coverage
# instrumentation, ASan and UBSan; the targets themselves link libFuzzer.
if(HYDROLINK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HYDROLINK_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(hydrolink_core PUBLIC -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer -gline-tables-only)
  target_link_options(hydrolink_core INTERFACE -fsanitize=address,undefined)
  add_subdirectory(fuzz)
endif()
