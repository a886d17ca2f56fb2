// The farm's own rules that need no cluster: how a clip is cut into chunks, and how an exit
// code list of slurm.conf is read.
#include <catch2/catch.hpp>

#include "farm/chunks.h"
#include "farm/slurm.h"
#include "farm/submit.h"

using namespace animconv::farm;

namespace {

// The chunks cover first..last in order, without gap or overlap, tasks numbered from 0.
void requireTiling(const std::vector<Chunk>& chunks, int64_t first, int64_t last) {
  REQUIRE_FALSE(chunks.empty());
  int64_t next = first;
  for (size_t i = 0; i < chunks.size(); ++i) {
    CHECK(chunks[i].task == static_cast<int>(i));
    CHECK(chunks[i].first == next);
    CHECK(chunks[i].frames() >= 1);
    next = chunks[i].last + 1;
  }
  CHECK(next == last + 1);
}

}  // namespace

TEST_CASE("a clip cut into N chunks: N contiguous ranges whose sizes differ by one frame at most") {
  for (int n : {1, 2, 3, 4, 7, 16}) {
    const auto chunks = cutIntoChunks(40, 60, {n, 0});  // 21 frames
    INFO(n << " chunks");
    REQUIRE(chunks.size() == static_cast<size_t>(n));
    requireTiling(chunks, 40, 60);
    int64_t shortest = 1 << 30, longest = 0;
    for (const auto& c : chunks) shortest = std::min(shortest, c.frames()), longest = std::max(longest, c.frames());
    CHECK(longest - shortest <= 1);
    CHECK(chunks.front().frames() == longest);  // the longer ones first
  }
  // 7 chunks of 21 frames: 3 each; 3 chunks: 7 each.
  CHECK(cutIntoChunks(0, 20, {7, 0})[6].first == 18);
  CHECK(cutIntoChunks(0, 20, {3, 0})[1].first == 7);
  // More chunks than frames: one frame each, never an empty chunk.
  const auto many = cutIntoChunks(0, 4, {9, 0});
  CHECK(many.size() == 5);
  requireTiling(many, 0, 4);
}

TEST_CASE("a clip cut into chunks of K frames: the last one shorter") {
  const auto chunks = cutIntoChunks(0, 981, {0, 100});
  REQUIRE(chunks.size() == 10);
  requireTiling(chunks, 0, 981);
  CHECK(chunks[0].frames() == 100);
  CHECK(chunks[9].first == 900);
  CHECK(chunks[9].frames() == 82);
  CHECK(cutIntoChunks(5, 5, {0, 100}).size() == 1);
  CHECK_THROWS(cutIntoChunks(0, 9, {2, 5}));  // one rule, not both
  CHECK_THROWS(cutIntoChunks(9, 0, {2, 0}));
}

TEST_CASE("RequeueExit's list of exit codes, as slurm.conf writes it") {
  CHECK(exitCodeListed("75", 75));
  CHECK_FALSE(exitCodeListed("75", 74));
  CHECK(exitCodeListed("1-9,18,75", 75));
  CHECK(exitCodeListed("1-9,18", 4));
  CHECK_FALSE(exitCodeListed("1-9,18", 17));
  CHECK_FALSE(exitCodeListed("(null)", 75));
  CHECK_FALSE(exitCodeListed("", 75));
}

TEST_CASE("the plates array's default bound: a task a responding node, none for one, one when unknown") {
  CHECK(animconv::farm::plateTasksFor(std::nullopt) == 1);  // sinfo did not answer
  CHECK(animconv::farm::plateTasksFor(0) == 1);             // no node responds now: which will run the tasks is not known
  CHECK(animconv::farm::plateTasksFor(1) == 0);             // one node: the render tasks trace their own
  CHECK(animconv::farm::plateTasksFor(2) == 2);
  CHECK(animconv::farm::plateTasksFor(16) == 16);
}
