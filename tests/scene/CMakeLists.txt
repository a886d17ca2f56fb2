animconv_test(scene
  SOURCES scene_test.cpp bad_scenes_test.cpp group_scene_test.cpp
  DEPS animconv::scene)

# Every scene in scenes/ against scenes/scene.schema.json, so the two cannot drift. Debian's
# python3 (where python3-jsonschema is), isolated (-I) from the caller's PYTHONPATH and user
# site: not the first python3 on PATH, which may be a virtualenv's or pyenv's.
find_program(ANIMCONV_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME "scene: every scene matches scene.schema.json"
  COMMAND ${ANIMCONV_DEBIAN_PYTHON3} -I ${CMAKE_CURRENT_SOURCE_DIR}/validate_scenes.py
          ${PROJECT_SOURCE_DIR}/scenes/scene.schema.json ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties("scene: every scene matches scene.schema.json" PROPERTIES LABELS scene)
