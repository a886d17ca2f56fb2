#include "behavior/bml.h"

#include <fmt/format.h>

#include "behavior/face_bml.h"
#include "core/atomic_file.h"

namespace animconv::behavior {

std::string xmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string bmlTime(double t) { return fmt::format("{:.3f}", std::abs(t) < 5e-4 ? 0.0 : t); }

void appendSpeech(BmlBlock& block, const speech::Turn& turn) {
  std::string text;
  int n = 0;
  for (const auto& phrase : turn.phrases)
    for (const auto& word : phrase.words) {
      if (n > 0) text += ' ';
      text += fmt::format("<sync id=\"w{}\"/>{}", n++, xmlEscape(word.text));
    }
  text += fmt::format("<sync id=\"w{}\"/>", n);
  block.elements.push_back(
      fmt::format("<speech id=\"speech-{:02}\" start=\"0\">\n    <text>{}</text>\n  </speech>", turn.index, text));
}

static const char* bmlMode(const std::string& hands) {
  if (hands == "left") return "LEFT_HAND";
  if (hands == "right") return "RIGHT_HAND";
  return "BOTH_HANDS";
}

void appendGestures(BmlBlock& block, const AgentScore& speaker) {
  for (const Gesture& g : speaker.gestures) {
    if (g.aborted || g.words.empty() || g.words.front().turn != block.turn) continue;
    const GesturePhases& p = g.phases;
    const double o = block.origin;
    std::string e = fmt::format(
        "<gesture id=\"{}\" lexeme=\"{}\" mode=\"{}\" start=\"{}\" ready=\"{}\" strokeStart=\"{}\" stroke=\"{}\" "
        "strokeEnd=\"{}\" relax=\"{}\" end=\"{}\" animconv:type=\"{}\" animconv:concept=\"{}\"",
        g.id, g.type == "beat" ? "BEAT" : xmlEscape(g.conceptName), bmlMode(g.hands), bmlTime(p.start - o),
        bmlTime(p.ready - o), bmlTime(p.strokeStart - o), bmlTime(p.stroke - o), bmlTime(p.strokeEnd - o),
        bmlTime(p.relax - o), bmlTime(p.end - o), g.type, xmlEscape(g.conceptName));
    if (g.superimposedOn) e += fmt::format(" animconv:superimposedOn=\"{}\"", *g.superimposedOn);
    if (g.coarticulated) e += " animconv:coarticulated=\"true\"";
    if (g.foreshortened) e += " animconv:foreshortened=\"true\"";
    e += "/>";
    block.elements.push_back(std::move(e));
  }
}

std::vector<BmlBlock> bmlBlocks(const Score& score, const speech::Timeline& timeline) {
  std::vector<BmlBlock> blocks;
  for (const auto& turn : timeline.turns) {
    BmlBlock b;
    b.turn = turn.index;
    b.id = fmt::format("turn-{:02}", turn.index);
    b.characterId = turn.speaker;
    b.language = timeline.language;
    b.origin = turn.start;
    appendSpeech(b, turn);
    for (const auto& agent : score.agents)
      if (agent.agent == turn.speaker) appendGestures(b, agent);
    appendFaceGazeHead(b, score, timeline, turn);
    blocks.push_back(std::move(b));
    for (auto& listener : listenerBlocks(score, timeline, turn)) blocks.push_back(std::move(listener));
  }
  return blocks;
}

std::string formatBml(const BmlBlock& block) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<bml xmlns=\"{}\" xmlns:animconv=\"{}\" id=\"{}\" characterId=\"{}\" xml:lang=\"{}\">\n",
                     kBmlNamespace, kAnimconvNamespace, block.id, xmlEscape(block.characterId),
                     xmlEscape(block.language));
  for (const auto& e : block.elements) out += "  " + e + "\n";
  out += "</bml>\n";
  return out;
}

void writeBml(const std::filesystem::path& dir, const Score& score, const speech::Timeline& timeline) {
  namespace fs = std::filesystem;
  const auto blocks = bmlBlocks(score, timeline);
  for (const auto& b : blocks) writeFileAtomic(dir / (b.id + ".xml"), formatBml(b));
  // A shorter conversation than the last run's leaves no stale turns behind.
  if (fs::exists(dir))
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("turn-", 0) != 0 || entry.path().extension() != ".xml") continue;
      bool current = false;
      for (const auto& b : blocks) current = current || name == b.id + ".xml";
      if (!current) removeOutput(entry.path());
    }
}

}  // namespace animconv::behavior
