// Forward kinematics of the committed figures: the rest pose stands on the floor facing +Z,
// rotations move segments rigidly about their joints, and Euler angles round-trip.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "figure/figure_model.h"
#include "figure/kinematics.h"

using namespace animconv::figure;

namespace {
glm::dvec3 positionOf(const FigureModel& f, const std::vector<glm::dmat4>& world, const std::string& joint) {
  return glm::dvec3(world[size_t(*f.find(joint))][3]);
}
}  // namespace

TEST_CASE("the rest pose stands upright, arms down, facing +Z, the left side at +X") {
  const FigureModel f = loadFigureModel("models/jack-tall.glb");
  const auto world = f.skeleton().forward(f.skeleton().restPose());
  const glm::dvec3 lWrist = positionOf(f, world, "l_radiocarpal");
  const glm::dvec3 lShoulder = positionOf(f, world, "l_shoulder");
  CHECK(lWrist.x > 0.1);
  CHECK(positionOf(f, world, "r_radiocarpal").x < -0.1);
  CHECK(lWrist.x == Approx(lShoulder.x));  // hanging straight down
  CHECK(lWrist.y < lShoulder.y - 0.5);
  CHECK(positionOf(f, world, "l_talocrural").y > 0.0);
  CHECK(positionOf(f, world, "l_talocrural").y < 0.12);
  CHECK(positionOf(f, world, "l_eyeball_joint").y == Approx(f.measures.eyeHeight).margin(1e-4));
  CHECK(positionOf(f, world, "l_eyeball_joint").z > positionOf(f, world, "skullbase").z);  // eyes in front
  // segmentLength is written to 0.1 mm.
  CHECK(glm::distance(lShoulder, lWrist) ==
        Approx(f.joint("l_shoulder").segmentLength + f.joint("l_elbow").segmentLength).margin(2e-4));
}

TEST_CASE("flexing the elbow turns the forearm forward about the elbow, keeping its length") {
  const FigureModel f = loadFigureModel("models/jack-stout.glb");
  const Skeleton skeleton = f.skeleton();
  Pose pose = skeleton.restPose();
  pose.rotations[size_t(*f.find("l_elbow"))] = rotationFromEulerXYZ({-90, 0, 0});
  const auto world = skeleton.forward(pose);
  const glm::dvec3 elbow = positionOf(f, world, "l_elbow");
  const glm::dvec3 wrist = positionOf(f, world, "l_radiocarpal");
  const double forearm = glm::length(f.joint("l_radiocarpal").restTranslation);
  CHECK(glm::distance(elbow, wrist) == Approx(forearm).epsilon(1e-9));
  CHECK(wrist.z - elbow.z == Approx(forearm).epsilon(1e-9));  // forward
  CHECK(f.joint("l_elbow").segmentLength == Approx(forearm).margin(1e-4));
  CHECK(wrist.y == Approx(elbow.y).margin(1e-9));
  // Moving the root carries the whole figure.
  pose.rootTranslation += glm::dvec3(1.0, 0.0, 0.0);
  const auto moved = skeleton.forward(pose);
  CHECK(positionOf(f, moved, "l_radiocarpal").x == Approx(wrist.x + 1.0));
}

TEST_CASE("Euler XYZ angles and rotations round-trip within every joint's range") {
  const FigureModel f = loadFigureModel("models/jack-tall.glb");
  for (const ModelJoint& j : f.joints) {
    // A point inside the range on each axis (not at +-90 on y, Euler XYZ's singularity).
    const glm::dvec3 e{0.3 * j.limits->x[0] + 0.6 * j.limits->x[1], 0.5 * j.limits->y[0] + 0.2 * j.limits->y[1],
                       0.7 * j.limits->z[0] + 0.2 * j.limits->z[1]};
    if (std::fabs(e.y) > 80.0) continue;
    const glm::dvec3 back = eulerXYZFromRotation(rotationFromEulerXYZ(e));
    INFO(j.name);
    CHECK(back.x == Approx(e.x).margin(1e-6));
    CHECK(back.y == Approx(e.y).margin(1e-6));
    CHECK(back.z == Approx(e.z).margin(1e-6));
    CHECK(j.limits->contains(back, 1e-6));
  }
  CHECK(RangeOfMotion{{0, 10}, {0, 0}, {-5, 5}}.clamp({20, 3, -9}) == glm::dvec3(10, 0, -5));
}
