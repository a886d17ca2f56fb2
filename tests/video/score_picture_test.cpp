// score.png from a score and a timeline made by hand.
#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>

#include "hand_made_score.h"
#include "test_support.h"
#include "video/score_layout.h"
#include "video/score_picture.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

const video::ScoreRow& row(const video::AgentBand& band, const std::string& title) {
  for (const auto& r : band.rows)
    if (r.title == title) return r;
  FAIL("no row " << title);
  throw;
}

size_t marksLabelled(const video::ScoreRow& r, const std::string& label) {
  return static_cast<size_t>(std::count_if(r.marks.begin(), r.marks.end(), [&](const auto& m) { return m.label == label; }));
}

}  // namespace

TEST_CASE("the layout has a band per agent and a row per channel") {
  const auto layout = video::layoutScore(test::handMadeScore(), test::handMadeTimeline());
  REQUIRE(layout.bands.size() == 2);
  CHECK(layout.duration == 3.0);
  const auto& gilbert = layout.bands[0];
  CHECK(gilbert.agent == "Gilbert");
  std::vector<std::string> titles;
  for (const auto& r : gilbert.rows) titles.push_back(r.title);
  CHECK(titles == std::vector<std::string>{"speech", "gesture", "face", "gaze", "head"});

  const auto& speech = row(gilbert, "speech");
  CHECK(marksLabelled(speech, "check") == 1);
  CHECK(marksLabelled(speech, "H*") == 1);      // the accent on "check"
  CHECK(marksLabelled(speech, "H-H%") == 1);    // the question's boundary tone
  CHECK(marksLabelled(speech, "yes") == 0);     // George's word is in George's band
  CHECK(marksLabelled(row(layout.bands[1], "speech"), "yes") == 1);

  // Five phases: preparation, hold, stroke, hold, retraction; named once.
  const auto& gesture = row(gilbert, "gesture");
  CHECK(gesture.marks.size() == 5);
  CHECK(marksLabelled(gesture, "iconic: check") == 1);

  // AU1 and AU2 overlap: two lanes.
  const auto& face = row(gilbert, "face");
  CHECK(face.lanes == 2);
  CHECK(marksLabelled(face, "AU45") == 1);

  // Gaze holds from one shift to the next, the last to the end.
  const auto& gaze = row(gilbert, "gaze");
  REQUIRE(gaze.marks.size() == 2);
  CHECK(gaze.marks[0].end == 1.2);
  CHECK(gaze.marks[1].end == 3.0);
  CHECK(marksLabelled(row(layout.bands[1], "head"), "NOD x2") == 1);
}

TEST_CASE("lanes keep overlapping marks apart") {
  std::vector<video::ScoreMark> marks(4);
  const double spans[4][2] = {{0, 1}, {0.5, 1.5}, {1.0, 2.0}, {1.6, 1.8}};
  for (int i = 0; i < 4; ++i) marks[i].start = spans[i][0], marks[i].end = spans[i][1];
  CHECK(video::assignLanes(marks) == 2);
  CHECK(marks[0].lane == 0);
  CHECK(marks[1].lane == 1);
  CHECK(marks[2].lane == 0);
  CHECK(marks[3].lane == 1);
}

TEST_CASE("in a group the gaze row names the agent looked at") {
  behavior::AgentScore alice;
  alice.agent = "Alice";
  alice.gaze = {{0.0, 0.3, "other", {0, 1.6, 0}, "beginning-of-turn", "Gilbert"},
                {1.0, 0.3, "away-left", {1, 1.4, 0}, "planning", ""},
                {2.0, 0.3, "other", {0, 1.6, 1}, "end-of-turn", "George"},
                {3.0, 0.2, "other", {0, 1.6, 1}, "dyad", ""}};
  const video::ScoreRow row = video::gazeRow(alice, 4.0);
  REQUIRE(row.marks.size() == 4);
  CHECK(row.marks[0].label == "Gilbert");
  CHECK(row.marks[1].label == "away-left");
  CHECK(row.marks[2].label == "George");
  CHECK(row.marks[3].label == "other");  // two agents: the other is the only one
  CHECK(row.marks[2].end == 3.0);
}

TEST_CASE("score.png draws the stroke where the timeline puts it") {
  const fs::path dir = test::scratchDir("video-score-png");
  const auto layout = video::layoutScore(test::handMadeScore(), test::handMadeTimeline());
  video::ScorePictureStyle style;
  video::writeScorePicture(dir / "score.png", layout, style);
  OIIO::ImageBuf img((dir / "score.png").string());
  REQUIRE(img.read());
  const auto& spec = img.spec();
  CHECK(spec.nchannels == 3);
  CHECK(spec.width > static_cast<int>(3.0 * style.pixelsPerSecond));

  // The stroke (0.9-1.3 s) is the dark blue of the gesture row: find that colour in the
  // column at 1.1 s and in no column outside the gesture's stroke.
  auto columnHasStroke = [&](double t) {
    const int x = style.labelWidth + 10 + static_cast<int>(t * style.pixelsPerSecond);
    for (int y = 0; y < spec.height; ++y) {
      float px[3];
      img.getpixel(x, y, px, 3);
      if (std::abs(px[0] - 0.12f) < 0.01f && std::abs(px[1] - 0.35f) < 0.01f && std::abs(px[2] - 0.70f) < 0.01f)
        return true;
    }
    return false;
  };
  CHECK(columnHasStroke(1.1));
  CHECK_FALSE(columnHasStroke(0.6));
  CHECK_FALSE(columnHasStroke(2.5));
}

TEST_CASE("a directed clip's score has a camera band with a mark per shot") {
  direction::ShotList shots;
  shots.fps = 30;
  shots.frameCount = 90;
  direction::Shot wide, closer;
  wide.first = 0, wide.last = 44, wide.kind = "establishing";
  closer.first = 45, closer.last = 89, closer.kind = "closer", closer.subject = "Gilbert";
  shots.shots = {wide, closer};
  const auto layout = video::layoutScore(test::handMadeScore(), test::handMadeTimeline(), &shots);
  REQUIRE(layout.bands.size() == 3);
  CHECK(layout.bands[2].agent == "camera");
  const auto& r = row(layout.bands[2], "shots");
  REQUIRE(r.marks.size() == 2);
  CHECK(r.marks[0].label == "wide");
  CHECK(r.marks[1].label == "closer Gilbert");
  CHECK(r.marks[1].start == Approx(1.5));  // the cut at frame 45
  CHECK(r.marks[1].end == Approx(3.0));
  // Without shots (a run folder from before direction) the picture has the agents' bands only.
  CHECK(video::layoutScore(test::handMadeScore(), test::handMadeTimeline()).bands.size() == 2);
  const auto dir = test::scratchDir("score-picture-camera");
  video::writeScorePicture(dir / "score.png", layout);
  OIIO::ImageBuf png((dir / "score.png").string());
  const auto withoutCamera = test::scratchDir("score-picture-no-camera");
  video::writeScorePicture(withoutCamera / "score.png", video::layoutScore(test::handMadeScore(), test::handMadeTimeline()));
  OIIO::ImageBuf plain((withoutCamera / "score.png").string());
  REQUIRE(png.init_spec(png.name(), 0, 0));
  REQUIRE(plain.init_spec(plain.name(), 0, 0));
  CHECK(png.spec().height > plain.spec().height);  // the camera's band is drawn
}
