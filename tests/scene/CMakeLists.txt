animconv_test(scene
  SOURCES scene_test.cpp bad_scenes_test.cpp
  DEPS animconv::scene)

# Every scene in scenes/ against scenes/scene.schema.json, so the two cannot drift.
add_test(NAME "scene: every scene matches scene.schema.json"
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_scenes.py
          ${PROJECT_SOURCE_DIR}/scenes/scene.schema.json ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties("scene: every scene matches scene.schema.json" PROPERTIES LABELS scene)
