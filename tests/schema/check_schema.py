#!/usr/bin/env python3
"""Keeps scenarios/schema.json and the C++ parser in agreement: every shipped
scenario must validate against the schema, and every corpus file the C++
validator rejects for a reason the schema can express must fail it too."""
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "scenarios" / "schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

failures = 0
shipped = sorted((root / "scenarios").glob("*.json"))
shipped = [p for p in shipped if p.name != "schema.json"]
for path in shipped:
    errors = list(validator.iter_errors(json.loads(path.read_text())))
    if errors:
        failures += 1
        print(f"FAIL {path.name}: {errors[0].message} at {list(errors[0].absolute_path)}")

# Corpus files whose problem is structural (types, keys, ranges, enums).
corpus = root / "tests" / "bad_scenarios"
semantic_only = {"wind_fixed_wing_no_headway.json", "wind_vtol_no_headway.json", "vtol_transition_airspeed_above_max.json", "fixed_wing_sector_radius.json", "wind_above_max_speed.json", "target_budget_fleet_too_small.json", "reach_forest_too_dense.json", "reach_goal_in_collision.json", "reach_start_outside.json", "reach_zero_step.json", "infinite_sweep.json", "sweep_too_wide.json", "huge_product.json", "duplicate_experiment.json", "bad_version.json",
                 # geometry and files: what the polygons are, what the files hold
                 "area_corner_home_polygon.json", "area_feature_missing.json", "area_feature_name.json",
                 "area_hole_outside.json", "area_missing_file.json", "area_no_fly_covers_all.json",
                 "area_no_fly_covers_home.json", "area_not_polygon.json", "area_self_intersecting.json",
                 "area_two_vertices.json", "datum_outside.json", "area_multipolygon_overlap.json",
                 "area_parts_overlap.json", "area_parts_bad_ring.json",
                 # target priors: what the raster files hold, where the prior lies
                 "target_raster_missing.json", "target_npy_header.json", "target_npy_dtype.json",
                 "target_npy_size.json", "target_raster_negative.json", "target_raster_nan.json",
                 "target_raster_zeros.json", "target_prior_outside.json", "target_evaluate_area_cube.json", "target_shape_wraps.json",
                 "target_shape_huge.json", "target_tiff_no_crs.json", "area_crs_unknown.json",
                 # the 1e7 m bound on local vertices (not in the schema's numbers)
                 "area_vertex_1e300.json",
                 # work estimates: products of the area, sweep and grid sizes
                 "work_sweep_too_fine.json", "work_camera_too_fine.json", "work_lattice_too_large.json",
                 "work_prior_grid_too_fine.json",
                 # mission files: what the .plan / WPL files hold
                 "mission_not_json.json", "mission_wrong_filetype.json", "mission_wrong_version.json",
                 "mission_missing_coordinate.json", "mission_non_numeric.json", "mission_latitude.json",
                 "mission_frame.json", "mission_empty.json", "mission_no_navigation.json", "mission_wpl_header.json",
                 "mission_wpl_fields.json", "mission_missing_file.json",
                 # bases and batteries: where a base lies, what a battery can reach
                 "energy_base_outside.json", "energy_base_in_no_fly.json", "energy_battery_too_small.json",
                 "vtol_battery_too_small.json",
                 # what a vehicle type models: a VTOL's altitude reference
                 "vtol_altitude_ref_terrain.json",
                 # terrain models: what the raster holds, where it lies, which regions have one
                 "terrain_missing_file.json", "terrain_unreadable.json", "terrain_no_crs_geographic.json",
                 "terrain_region_no_crs.json", "terrain_area_outside.json", "terrain_home_outside.json",
                 "terrain_nodata.json", "terrain_ref_without_model.json", "terrain_amsl_below_ground.json",
                 "terrain_occlusion_without_model.json",
                 # which parameters a planner declares (the schema lists their union)
                 "reach_ompl_param_of_another_planner.json",
                 # building files: what they hold, and the origin they need
                 "buildings_no_polygons.json", "buildings_negative_height.json", "buildings_missing_file.json",
                 "buildings_height_property_absent.json", "buildings_no_origin.json", "buildings_height_not_number.json",
                 "buildings_bow_tie.json",
                 # terrain worlds: where start, goal, window and bounds lie against the model; what goes with it
                 "terrain_world_start_below.json", "terrain_world_goal_too_close.json",
                 "terrain_world_window_outside.json", "terrain_world_nodata.json", "terrain_world_missing_file.json",
                 "terrain_world_generators.json", "terrain_world_bounds_outside.json", "terrain_world_bounds_outside_model.json",
                 "terrain_world_latlon_no_origin.json", "terrain_world_buildings.json"}
checked = 0
for path in sorted(corpus.glob("*.json")):
    try:
        doc = json.loads(path.read_text())
    except ValueError:
        continue  # syntax errors are not the schema's business
    if path.name in semantic_only:
        continue
    checked += 1
    if validator.is_valid(doc):
        failures += 1
        print(f"FAIL {path.name}: the C++ validator rejects it but the schema accepts it")

print(f"{len(shipped)} shipped scenarios, {checked} invalid corpus files checked against the schema")
print(f"{len(shipped) + checked - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
