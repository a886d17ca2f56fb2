// bank.srt from a speech timeline made by hand.
#include <catch2/catch.hpp>

#include "hand_made_score.h"
#include "video/subtitles.h"

using namespace animconv;

TEST_CASE("SRT timestamps are hours:minutes:seconds,milliseconds") {
  CHECK(video::srtTimestamp(0) == "00:00:00,000");
  CHECK(video::srtTimestamp(1.5) == "00:00:01,500");
  CHECK(video::srtTimestamp(3725.0424) == "01:02:05,042");
}

TEST_CASE("one cue per turn, speaker and text, timed to the turn") {
  const auto cues = video::subtitleCues(test::handMadeTimeline());
  REQUIRE(cues.size() == 2);
  CHECK(cues[0].speaker == "Gilbert");
  CHECK(cues[0].start == 0.1);
  CHECK(cues[0].end == 1.5);
  CHECK(video::srtText(cues, 0, 3) ==
        "1\n00:00:00,100 --> 00:00:01,500\nGilbert: Do you have a blank check?\n\n"
        "2\n00:00:01,900 --> 00:00:02,800\nGeorge: Yes, I do.\n\n");
}

TEST_CASE("a clip's subtitles count from the clip's start and stop at its end") {
  const auto cues = video::subtitleCues(test::handMadeTimeline());
  CHECK(video::srtText(cues, 1.0, 2.0) ==
        "1\n00:00:00,000 --> 00:00:00,500\nGilbert: Do you have a blank check?\n\n"
        "2\n00:00:00,900 --> 00:00:01,000\nGeorge: Yes, I do.\n\n");
  CHECK(video::srtText(cues, 1.5, 1.9).empty());
}

TEST_CASE("a turn too long for two lines is cut at its phrase boundaries") {
  speech::Timeline t;
  speech::Turn turn;
  turn.speaker = "George";
  turn.text = "Get the check made out to you for fifty dollars, and then I can withdraw fifty dollars for you.";
  turn.start = 0;
  turn.end = 6;
  const char* phrases[][8] = {{"get", "the", "check", "made", "out", "to", "you", nullptr},
                              {"for", "fifty", "dollars", nullptr},
                              {"and", "then", "i", "can", "withdraw", nullptr},
                              {"fifty", "dollars", "for", "you", nullptr}};
  double at = 0;
  for (auto& words : phrases) {
    speech::Phrase p;
    p.start = at;
    for (int i = 0; words[i]; ++i, at += 0.3) p.words.push_back(test::word(words[i], at, at + 0.3));
    p.end = at;
    turn.phrases.push_back(p);
  }
  t.turns = {turn};
  const auto cues = video::subtitleCues(t);
  REQUIRE(cues.size() == 2);
  CHECK(cues[0].text == "Get the check made out to you for fifty dollars,");
  CHECK(cues[1].text == "and then I can withdraw fifty dollars for you.");
  CHECK(cues[0].start == turn.phrases[0].start);
  CHECK(cues[0].end == turn.phrases[1].end);
  CHECK(cues[1].start == turn.phrases[2].start);
  for (const auto& c : cues) CHECK(video::wrapSubtitleLines(c.speaker + ": " + c.text).size() <= 2);
}
