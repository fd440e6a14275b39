# Scene loader tests, and the shipped scenes checked against the published JSON Schema
# (meshes/scene/scene.schema.json): only when ressort::scene is built.
if(RESSORT_BUILD_SCENE)
add_executable(scene_tests scene_loader_test.cpp scene_colliders_test.cpp scene_bodies_test.cpp)
target_link_libraries(scene_tests PRIVATE ressort::scene GTest::gtest_main ressort_warnings)
target_compile_definitions(scene_tests PRIVATE
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}"
  RESSORT_BAD_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes"
  RESSORT_TEST_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  RESSORT_MODELS_DIR="${PROJECT_SOURCE_DIR}/meshes/models")
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60)

# The schema test uses Debian's python3 (python3-jsonschema): the python3 first on PATH may be a
# pyenv one without the module, hence NO_DEFAULT_PATH.
find_program(RESSORT_SYSTEM_PYTHON python3 NO_DEFAULT_PATH PATHS /usr/bin)
set(ressort_has_jsonschema FALSE)
if(RESSORT_SYSTEM_PYTHON)
  execute_process(COMMAND ${RESSORT_SYSTEM_PYTHON} -c "import jsonschema"
                  RESULT_VARIABLE ressort_jsonschema_rc OUTPUT_QUIET ERROR_QUIET)
  if(ressort_jsonschema_rc EQUAL 0)
    set(ressort_has_jsonschema TRUE)
  endif()
endif()

set(ressort_schema ${PROJECT_SOURCE_DIR}/meshes/scene/scene.schema.json)
file(GLOB ressort_shipped_scenes CONFIGURE_DEPENDS ${RESSORT_SCENES_DIR}/*.json)
file(GLOB ressort_extreme_scenes CONFIGURE_DEPENDS ${RESSORT_SCENES_DIR}/extreme/*.json)
if(ressort_has_jsonschema)
  foreach(scene IN LISTS ressort_shipped_scenes)
    get_filename_component(stem ${scene} NAME_WE)
    add_test(NAME scene_schema.${stem}
             COMMAND ${RESSORT_SYSTEM_PYTHON} -m jsonschema -i ${scene} ${ressort_schema})
  endforeach()
  # The tests' own scenes (tests/meshes/scenes/: the two-body scene) follow the format too.
  file(GLOB ressort_test_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json)
  foreach(scene IN LISTS ressort_test_scenes)
    get_filename_component(stem ${scene} NAME_WE)
    add_test(NAME scene_schema.test.${stem}
             COMMAND ${RESSORT_SYSTEM_PYTHON} -m jsonschema -i ${scene} ${ressort_schema})
  endforeach()
  foreach(scene IN LISTS ressort_extreme_scenes)
    get_filename_component(stem ${scene} NAME)
    string(REGEX REPLACE "\\.json$" "" stem "${stem}")
    add_test(NAME scene_schema.extreme.${stem}
             COMMAND ${RESSORT_SYSTEM_PYTHON} -m jsonschema -i ${scene} ${ressort_schema})
  endforeach()
  # Known-bad scenes must be rejected, for the stated reason (so the schema test can fail: a
  # schema that accepted everything would fail these).
  add_test(NAME scene_schema.rejects_misspelled_key
           COMMAND ${RESSORT_SYSTEM_PYTHON} -m jsonschema
                   -i ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes/misspelled_key.json ${ressort_schema})
  set_tests_properties(scene_schema.rejects_misspelled_key PROPERTIES
                       PASS_REGULAR_EXPRESSION "'stifness' was unexpected")
  add_test(NAME scene_schema.rejects_negative_stiffness
           COMMAND ${RESSORT_SYSTEM_PYTHON} -m jsonschema
                   -i ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes/negative_stiffness.json ${ressort_schema})
  set_tests_properties(scene_schema.rejects_negative_stiffness PROPERTIES
                       PASS_REGULAR_EXPRESSION "-5 is less than or equal to the minimum of 0")
else()
  message(STATUS "ressort: scene_schema test skipped: /usr/bin/python3 has no jsonschema module")
  add_test(NAME scene_schema
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIP: /usr/bin/python3 has no jsonschema module (apt install python3-jsonschema)")
  set_tests_properties(scene_schema PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
endif()
endif()  # RESSORT_BUILD_SCENE

# ressort::meshes: import, welding, cloth and jelly networks, tet readers, export. The shared
# real-world meshes are read in place from ../shared/meshes (never copied); tests skip when absent.
add_executable(mesh_tests
  body_def_test.cpp
  mesh_import_test.cpp
  mesh_cloth_test.cpp
  mesh_jelly_test.cpp
  mesh_tet_readers_test.cpp
  mesh_bad_files_test.cpp
  mesh_manifest_test.cpp
  mesh_export_test.cpp
  mesh_polygon_readers_test.cpp
)
target_link_libraries(mesh_tests PRIVATE ressort::meshes ressort::engine GTest::gtest_main
                      ressort_warnings)
if(RESSORT_BUILD_SCENE)
  target_sources(mesh_tests PRIVATE mesh_scene_test.cpp)  # scenes with a "mesh" section
  target_link_libraries(mesh_tests PRIVATE ressort::scene)
endif()
target_compile_definitions(mesh_tests PRIVATE
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}"
  RESSORT_MODELS_DIR="${PROJECT_SOURCE_DIR}/meshes/models"
  RESSORT_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes")
ressort_discover_tests(mesh_tests HEAVY Cloth.HangingClothFromObjSettlesWithoutNan)
