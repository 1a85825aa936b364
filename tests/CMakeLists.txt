if(SARBENCH_FUZZ)
  add_executable(fuzz_scenario fuzz/fuzz_scenario.cpp)
  target_link_libraries(fuzz_scenario PRIVATE sarbench_experiments)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
endif()

find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(sarbench_tests
  areas/test_search_areas.cpp
  areas/test_full_coverage.cpp
  areas/test_track_placement.cpp
  areas/test_u_shaped_area.cpp
  areas/test_multi_part.cpp
  areas/test_spiral_polygons.cpp
  areas/test_lawnmower_frames.cpp
  areas/test_building_file.cpp
  areas/test_terrain_world_file.cpp
  areas/test_swept_coverage_reference.cpp
  test_coverage_patterns.cpp
  test_coverage_properties.cpp
  test_kinematics.cpp
  test_thesis_coverage.cpp
  test_scenario.cpp
  test_runner.cpp
  test_runner_scale.cpp
  test_plugins.cpp
  search/test_search.cpp
  search/test_area_detection.cpp
  search/test_search_properties.cpp
  search/test_orienteering.cpp
  search/test_wind_planners.cpp
  mission/test_mission_export.cpp
  mission/test_mission_terrain.cpp
  energy/test_energy.cpp
  energy/test_wind.cpp
  fleet/test_fleet.cpp
  flight/test_flight.cpp
  fixed_wing/test_fixed_wing.cpp
  fixed_wing/test_fixed_wing_wind.cpp
  fixed_wing/test_fixed_wing_sorties.cpp
  fixed_wing/test_vtol.cpp
  fixed_wing/test_vtol_sorties.cpp
  test_registry.cpp
  mission/test_mission_kind.cpp
  mission/test_qgc_missions.cpp
  terrain/test_terrain.cpp
  terrain/test_terrain_relief.cpp
  terrain/test_sensor_terrain.cpp
  terrain/test_detection_terrain.cpp
  terrain/test_scaled_coverage_bands.cpp
  terrain/test_terrain_sorties.cpp
)
target_link_libraries(sarbench_tests PRIVATE sarbench_experiments sarbench_analysis Catch2::Catch2WithMain)
# zlib decodes the hillshade's PNG back (terrain/test_terrain_relief.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(sarbench_tests PRIVATE ZLIB::ZLIB)
# Shared test helpers (support/).
target_include_directories(sarbench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# GeographicLib's geodesics check imported missions' path lengths independently.
target_include_directories(sarbench_tests SYSTEM PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(sarbench_tests PRIVATE ${GEOGRAPHICLIB_LIBRARY})
target_compile_definitions(sarbench_tests PRIVATE
  SARBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SARBENCH_BINARY="$<TARGET_FILE:sarbench>")
# The fleet tests check the partition with Boost.Geometry's own set operations.
find_package(Boost REQUIRED)
target_include_directories(sarbench_tests SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
catch_discover_tests(sarbench_tests)

# Our Dubins paths against OMPL's DubinsStateSpace: the one test (besides
# the reach backend) that includes OMPL, linked to it directly.
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 SARBENCH_TEST_OMPL_LIBRARY)
add_executable(sarbench_dubins_ompl_tests fixed_wing/test_dubins_ompl.cpp)
target_link_libraries(sarbench_dubins_ompl_tests PRIVATE sarbench_core ${SARBENCH_TEST_OMPL_LIBRARY}
                      Catch2::Catch2WithMain)
target_include_directories(sarbench_dubins_ompl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sarbench_dubins_ompl_tests SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
catch_discover_tests(sarbench_dubins_ompl_tests)

# Command-line tests: bad input gives one line and exit code 2.
add_test(NAME cli_bad_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenarios)

# The plane flies a shipped scenario end to end (issue 30).
add_test(NAME cli_fixed_wing_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixed_wing_run.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_vtol_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/vtol_run.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})

include(${CMAKE_CURRENT_SOURCE_DIR}/reach.cmake OPTIONAL)

# scenarios/schema.json and the C++ validator agree.
# Debian's python3 (with python3-jsonschema from .ci/setup), not a pyenv one.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
# Coverage figures on random polygons with holes and no-fly zones agree
# with shapely (GEOS), an independent implementation.
add_test(NAME areas_shapely_cross_check
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/areas/shapely_check.py $<TARGET_FILE:sarbench>)
# The same on a sample of the full-coverage property test's random non-star
# areas and multi-part areas: coverage_figures against shapely's union of
# the footprints, within 1e-4 of the area.
add_executable(sarbench_coverage_sample areas/coverage_sample.cpp)
target_link_libraries(sarbench_coverage_sample PRIVATE sarbench_experiments)
target_include_directories(sarbench_coverage_sample PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME areas_shapely_coverage_figures
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/areas/shapely_figures_check.py
          $<TARGET_FILE:sarbench_coverage_sample>)
# SAREnv equivalence (issue 11): pos under the disc model equals SAREnv's
# likelihood score, computed independently with numpy, on the shipped map
# and on every SAREnv map of ../shared/data/sarenv that is present.
file(GLOB SARENV_MAPS ${CMAKE_SOURCE_DIR}/../shared/data/sarenv/map_*.npy)
add_test(NAME sarenv_equivalence
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/search/sarenv_equivalence.py $<TARGET_FILE:sarbench>
          ${CMAKE_SOURCE_DIR}/scenarios/sarenv/map_1.npy ${SARENV_MAPS})
# The `area` evaluation against shapely (1e-3 relative) on the SAREnv maps
# and 20 generated priors; no pattern above the bounds of its budget.
add_test(NAME search_area_evaluation
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/search/area_evaluation.py $<TARGET_FILE:sarbench>
          ${CMAKE_SOURCE_DIR}/bench/generate_priors.py 20 ${CMAKE_SOURCE_DIR}/scenarios/sarenv/map_1.npy ${SARENV_MAPS})
add_test(NAME search_bounds
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/search/search_bounds_check.py $<TARGET_FILE:sarbench>
          ${CMAKE_SOURCE_DIR}/bench 3 ${CMAKE_SOURCE_DIR}/scenarios/sarenv/map_1.npy)
# pos <= poa on every trial of every shipped scenario with a target.
# Mixed fleets against the fleets they must equal (issue 30).
add_test(NAME fleet_mixed_profiles
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fleet/check_mixed_fleet.py $<TARGET_FILE:sarbench>)
add_test(NAME shipped_pos_within_poa
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/search/check_shipped_pos.py $<TARGET_FILE:sarbench>
          ${CMAKE_SOURCE_DIR}/scenarios)
# No saved path of a prior-aware pattern leaves its region or fleet part
# (shapely).
add_test(NAME prior_paths_inside_shapely
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/search/check_prior_paths_inside.py $<TARGET_FILE:sarbench>)
# Mission exports (issue 12): every .plan of area_sweep and the thesis
# scenario validates against a JSON Schema of QGroundControl's format and
# MAVSDK's import rules; WPL rows have 12 tab-separated fields.
add_test(NAME mission_files_schema
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mission/check_mission_files.py $<TARGET_FILE:sarbench>
          ${CMAKE_CURRENT_SOURCE_DIR}/mission/qgc_plan.schema.json
          ${CMAKE_SOURCE_DIR}/scenarios/area_sweep.json ${CMAKE_SOURCE_DIR}/scenarios/thesis_coverage.json
          ${CMAKE_CURRENT_SOURCE_DIR}/data/terrain/davos_slope.json)
# A trial flown in 13 battery sorties exports 13 missions, each valid,
# taking off where the last landed, together flying the trial's path.
add_test(NAME mission_sortie_exports
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mission/check_sortie_missions.py $<TARGET_FILE:sarbench>
          ${CMAKE_CURRENT_SOURCE_DIR}/mission/qgc_plan.schema.json ${CMAKE_CURRENT_SOURCE_DIR}/data/sorties_13.json)
# A VTOL's trial in 3 battery sorties: one VTOL mission per sortie
# (VTOL_TAKEOFF at its base, VTOL_LAND at the next), valid, together
# flying the trial's path.
add_test(NAME mission_vtol_sortie_exports
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mission/check_sortie_missions.py $<TARGET_FILE:sarbench>
          ${CMAKE_CURRENT_SOURCE_DIR}/mission/qgc_plan.schema.json ${CMAKE_CURRENT_SOURCE_DIR}/data/vtol_sorties.json 3 vtol)
# GeoJSON and KML exports of the same trials read back by ogrinfo and
# geopandas: counts, types, the local frame within 1 cm, arrival times.
add_test(NAME mission_gis_readers
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mission/check_gis_exports.py $<TARGET_FILE:sarbench>
          ${CMAKE_SOURCE_DIR}/scenarios/area_sweep.json ${CMAKE_SOURCE_DIR}/scenarios/thesis_coverage.json)
add_test(NAME scenario_schema COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py ${CMAKE_SOURCE_DIR})
# The schema's pattern, planner, generator, kind and best_angle_objective
# enums equal the names the registries hold (built-ins register beside
# their code, so nothing else lists them).
add_test(NAME scenario_schema_registries
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_registry_enums.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})

# Determinism across processes and thread counts, reach planners included.
add_test(NAME cli_determinism_reach
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/scenarios/thesis_rrt.json)

# The OMPL planner catalogue: 12 planners x 50 seeds in the thesis world,
# each saved path checked exactly without FCL, named in the OMPL log; and
# the same results across processes and thread counts.
add_test(NAME cli_ompl_catalogue
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/ompl_catalogue.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_determinism_ompl_catalogue
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/ompl_catalogue.json)
add_test(NAME cli_urban_rrt_star_paths_exact
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/urban_rrt_star.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_determinism_urban_rrt_star
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/urban_rrt_star.json)
# Optimising runs: progress curves, --jobs 1/2, exact paths, OMPL's reader.
add_test(NAME cli_anytime
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/anytime.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})

# Building worlds from GIS files (GeoJSON, GeoPackage, Shapefile, written
# with ogr2ogr): footprints block exactly their shape, every planner's paths
# exactly clear of them (checked without FCL), the shipped OpenStreetMap
# scenario included; and its results across processes and thread counts.
add_test(NAME cli_buildings_world
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/buildings_world.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_buildings_world PROPERTIES TIMEOUT 600)
# Terrain worlds: RRT and RRT-Connect over a Davos ridge, 50 seeds each,
# every path checked against the raster's own triangles exactly (GDAL,
# pyproj, closed-form segment-triangle distances; no FCL).
add_test(NAME cli_terrain_world
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/terrain_world.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_terrain_world PROPERTIES TIMEOUT 600)
add_test(NAME cli_determinism_terrain_world
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/tests/data/terrain/davos_ridge_reach.json)
add_test(NAME cli_determinism_buildings_world
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/scenarios/buildings_world.json)

# The same with sampled targets over several seeds (plans shared between
# the seeds of a pattern), a flight-time budget, ISRID and inverse cube.
add_test(NAME cli_determinism_search
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/search_seeds.json)

# The column table of docs/columns.md is generated from the column table.
add_test(NAME readme_columns_match_code
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_columns.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/docs/columns.md)

# Every fenced block marked `sh runnable` or `json runnable` in README.md
# and docs/*.md runs (docs/index.md, "Runnable snippets").
add_test(NAME doc_snippets_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_snippets.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(doc_snippets_run PROPERTIES TIMEOUT 300)

# Crash safety: SIGKILL at 20+ random moments, resumed each time.
add_test(NAME cli_kill_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/kill_resume.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/resume_reach.json 20)
# OMPL trials in worker processes: crash, abort, hang and memory guards
# (test hook debug_fault), the other trials unchanged, no worker left.
# Coverage trials in worker processes: a crashing, hanging or allocating
# pattern (test hook debug_fault) and --isolate.
add_test(NAME cli_coverage_isolation
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/coverage_isolation.sh $<TARGET_FILE:sarbench>)
add_test(NAME cli_worker_isolation
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/worker_isolation.sh $<TARGET_FILE:sarbench>)
# OMPL trials in workers between thousands of coverage trials in threads.
add_test(NAME cli_worker_mixed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/worker_mixed.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
# Workers under SIGKILL of the parent, SIGKILL of a worker and SIGINT:
# identical results after resume, exit 130, no orphan or zombie.
add_test(NAME cli_worker_signals
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/worker_signals.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/bench/thesis_ompl.json)
# Unwritable directories and a full disk: exit 1, rows intact and resumable.
# One SIGTERM/SIGINT with a long coverage trial in flight: exit 143/130 within 2 s, resumable.
add_test(NAME cli_sigterm_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sigterm_resume.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/sigterm_long.json)
set_tests_properties(cli_sigterm_resume PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "1 passed, 0 failed")
# Every writer against a full tmpfs: exit 1, nothing left; ENOSPC on the CSV header, then --resume.
add_test(NAME cli_full_disk
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/full_disk.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/full_disk.json)
set_tests_properties(cli_full_disk PROPERTIES TIMEOUT 60 SKIP_REGULAR_EXPRESSION "^SKIP:")
add_test(NAME cli_run_verdicts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_verdicts.sh $<TARGET_FILE:sarbench> ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli_run_summary
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_summary.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/scenarios)
set_tests_properties(cli_run_summary PROPERTIES PASS_REGULAR_EXPRESSION "ok: the run summary")
add_test(NAME cli_output_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_errors.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/scenarios/coverage_sweep.json)
include(${CMAKE_CURRENT_SOURCE_DIR}/analysis.cmake)

# FCL and OMPL load only in processes that plan reach trials.
add_test(NAME cli_lazy_reach_backend
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lazy_reach_backend.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})

# Idempotent reruns: --resume on a complete run and merge --force exit 0.
add_test(NAME cli_rerun
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/rerun.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR}/scenarios/coverage_sweep.json)

# The cluster scripts under the real engines (ctest -L cluster): a
# single-node Slurm cluster started by the test (job array, afterok merge,
# rerun, preemption and resume) and GNU parallel. Exit 77 = skipped (the
# daemons or tools cannot run here), with the reason in the output.
add_test(NAME cluster_slurm_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_array.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME cluster_gnu_parallel
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/gnu_parallel.sh $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
set_tests_properties(cluster_slurm_array cluster_gnu_parallel PROPERTIES
  LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 300)

# Layering: a library sees only the headers of what it links. Probes are
# built only by the test (EXCLUDE_FROM_ALL); the forbidden ones must fail.
foreach(probe allowed_includes:sarbench_analysis analysis_includes_experiments:sarbench_analysis
              experiments_includes_analysis:sarbench_experiments
              result_format_includes_experiments:sarbench_result_format
              core_includes_result_format:sarbench_core)
  string(REPLACE ":" ";" parts ${probe})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  if(name STREQUAL "allowed_includes")
    set(target layering_probe_allowed)
  else()
    set(target layering_probe_${name})
  endif()
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layering/${name}.cpp)
  target_link_libraries(${target} PRIVATE ${lib})
endforeach()
add_test(NAME layering_forbidden_includes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR})
# The floors of core/ (core/LAYERS): no folder includes one above it; the
# probe shows the check refusing an upward include and an undeclared folder.
add_test(NAME layering_core_floors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_core_layers.sh ${CMAKE_SOURCE_DIR}/core)
add_test(NAME layering_core_floors_probe
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/core_layers_probe.sh ${CMAKE_SOURCE_DIR}/core)
# Install rules, CMake package, plugins, .deb.
include(${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)

# These drive cmake on the build tree itself (building probe targets,
# installing, packaging): never at the same time.
set_tests_properties(layering_forbidden_includes install_and_plugin deb_package PROPERTIES RESOURCE_LOCK build_tree)

# The extension guide (docs/extending.md) is tested: a patch that follows it
# for a pattern and a column, applied to a copy of the tree, builds
# `sarbench` (ccache), runs a scenario and checks the schema and the column
# table (ctest -L extending).
add_test(NAME extension_guide
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extending/check_extension_guide.sh ${CMAKE_SOURCE_DIR} 2)
set_tests_properties(extension_guide PROPERTIES LABELS extending TIMEOUT 900)

# A wind sweep: calm rows as without wind, ground time held, headwinds past the maximum airspeed slower.
add_test(NAME cli_wind_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/wind_sweep.sh $<TARGET_FILE:sarbench>)
# Terrain (docs/terrain.md): Davos terrain following checked by an
# independent sampler (GDAL, pyproj, numpy), a flat model against none,
# tilted planes against a closed form.
add_test(NAME terrain_davos_independent_sampler
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_davos_terrain.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME terrain_flat_model_unchanged
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_flat_terrain.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
# Mission files over terrain (acceptance 4): .plan (schema, mode 3), KML
# (OGR) and GeoJSON (geopandas) at the model's ground + altitude_m within
# 0.1 m by an independent sampler; imported back, the same times.
add_test(NAME mission_terrain_exports
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mission/check_terrain_exports.py $<TARGET_FILE:sarbench>
          ${CMAKE_CURRENT_SOURCE_DIR}/mission/qgc_plan.schema.json ${CMAKE_SOURCE_DIR})
add_test(NAME terrain_tilted_plane_closed_form
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_tilted_plane.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
# The terrain figures (plot coverage's hillshade and contours, plot
# profile) against closed forms, gdaldem, the saved paths and the sampler.
add_test(NAME analysis_plots_terrain
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_terrain_plots.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
# Footprints scaled by the true height above the ground over tilted planes
# against shapely, built by the script from the saved paths and GDAL's heights.
add_test(NAME terrain_tilted_plane_coverage_shapely
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_tilted_coverage.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
# The area evaluation of a prior at the true footprint and disc over tilted
# planes against shapely's covered share of each cell; POS with occlusion
# over random hills against a line-of-sight sampler of the script's own.
add_test(NAME terrain_tilted_plane_area_pos_shapely
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_tilted_area_pos.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})
add_test(NAME terrain_occluded_pos_sampler
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/terrain/check_occluded_pos.py $<TARGET_FILE:sarbench> ${CMAKE_SOURCE_DIR})

# The tracked building extract is what its script makes from the Debian package.
add_test(NAME buildings_extract_current
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/buildings_extract_current.sh ${CMAKE_SOURCE_DIR}/scenarios/buildings)
