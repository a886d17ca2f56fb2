# Camera direction (after He, Cohen and Salesin '96): speech.json, score.json and
# animation.glb -> shots.json. The idioms are PaT-Nets (src/patnet/).
animconv_library(direction
  SOURCES shots.cpp animation_glb.cpp bounds.cpp figure_nodes.cpp figure_track.cpp cut_points.cpp cues.cpp idiom_net.cpp line_of_interest.cpp framing.cpp
          direct.cpp
  DEPS animconv::core animconv::scene animconv::speech animconv::behavior animconv::patnet TinyGLTF::TinyGLTF
       glm::glm fmt::fmt)
