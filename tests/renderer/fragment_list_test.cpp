// A work's fragments (renderer/fragment_list.hpp), written past the cache: each reads back bit for
// bit and in order, through the list's growth, after a clear that gives its blocks back and in
// the same blocks again, and on another thread than the one that wrote it.
#include "renderer/fragment_list.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace fb76 {
namespace {

// A fragment every byte of which depends on k (corners with a fraction, so no two agree).
Fragment numbered(int k) {
  Fragment f{k, -k, 0.25 + k, 0.5 - k, 1e-3 * k, {}};
  // Of six fragments, three a scanned centre's (a frame in the world, and its pixel's corners),
  // one a scanned centre's corners from another arithmetic, the others a leaf's own corners.
  if (k % 6 == 1) {
    PixelCorners& given = f.shape.emplace<PixelCorners>();
    for (int c = 0; c < 4; ++c) given.uv[c] = Vec2(1.0 / (k + c + 1), -1.0 / (k + c + 2));
    return f;
  }
  if (k % 2 == 0) {
    f.shape = ScannedCentre{Vec3(k, 2.0 / k, 3.5), Vec3(-k, 0.5, 1.0 / (k + 7)), Vec2(1.0 / (k + 3), 0.125 * k),
                            Vec2(-0.0625 * k, 2.0 / (k + 5)), FrameEnd(k % 4)};
    return f;
  }
  LeafCorners& corners = f.shape.emplace<LeafCorners>();
  for (int c = 0; c < 4; ++c) corners.xy[c] = Vec2(k + 0.125 * c, k - 0.0625 * c);
  corners.uv0 = Vec2(1.0 / (k + 1), -1.0 / (k + 2)), corners.uv1 = Vec2(1.0 / (k + 4), -1.0 / (k + 5));
  return f;
}

// Every field the same, bit for bit (the bytes between them, the padding after the kind of
// shape, are not compared: a copy need not keep them).
template <class T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool same(const Fragment& a, const Fragment& b) {
  return a.x == b.x && a.y == b.y && a.shape.index() == b.shape.index() && same_bytes(a.u, b.u) &&
         same_bytes(a.v, b.v) && same_bytes(a.eye_depth, b.eye_depth) &&
         same_bytes(a.corner_uv(), b.corner_uv()) && same_bytes(a.corner_xy(), b.corner_xy()) &&
         (a.centre() == nullptr) == (b.centre() == nullptr) &&
         (!a.centre() || (same_bytes(a.centre()->position, b.centre()->position) &&
                          same_bytes(a.centre()->normal, b.centre()->normal) && same_bytes(a.centre()->ju, b.centre()->ju) &&
                          same_bytes(a.centre()->jv, b.centre()->jv) && a.centre()->frame_end == b.centre()->frame_end));
}

// Whether the list holds numbered(first) .. numbered(first + n - 1), bit for bit.
::testing::AssertionResult holds(const FragmentList& list, int first, int n) {
  if (list.size() != static_cast<std::size_t>(n)) return ::testing::AssertionFailure() << "size " << list.size();
  int k = first;
  for (const Fragment& f : list) {
    const Fragment want = numbered(k);
    if (!same(f, want)) return ::testing::AssertionFailure() << "fragment " << k - first;
    ++k;
  }
  return ::testing::AssertionSuccess();
}

TEST(FragmentList, ReadsBackWhatWasPushedThroughItsGrowth) {
  FragmentList list;
  EXPECT_EQ(list.size(), 0u);
  EXPECT_TRUE(list.begin() == list.end());
  constexpr int kMany = 20000;  // many blocks
  std::vector<const Fragment*> where;
  for (int k = 0; k < kMany; ++k) {
    list.push_back(numbered(k));
    if (k % 97 == 0) where.push_back(&*std::next(list.begin(), k));
  }
  list.publish();
  EXPECT_TRUE(holds(list, 0, kMany));
  EXPECT_GE(list.capacity(), list.size());
  EXPECT_LT(list.capacity(), list.size() + FragmentList::kBlockRoom);  // no more room than one block's
  // A fragment stays where it was written (the forecast keeps pointers to them), and each
  // starts on a vector's boundary, as a streaming store needs.
  for (std::size_t w = 0; w < where.size(); ++w) {
    EXPECT_EQ(where[w], &*std::next(list.begin(), static_cast<std::ptrdiff_t>(97 * w)));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(where[w]) % 16, 0u);
  }
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&*list.begin()) % 64, 0u);
}

// A clear gives the list's blocks back to the pool, and the fragments pushed next are written in
// the same blocks again, the first first.
TEST(FragmentList, ClearGivesTheBlocksBackAndTheNextFragmentsTakeThemAgain) {
  FragmentList list;
  for (int k = 0; k < 1000; ++k) list.push_back(numbered(k));
  list.publish();
  // The first fragment of each block: 0, 256, 512, 768.
  std::vector<const Fragment*> blocks;
  for (std::size_t k = 0; k < 1000; k += FragmentList::kBlockRoom)
    blocks.push_back(&*std::next(list.begin(), static_cast<std::ptrdiff_t>(k)));
  ASSERT_EQ(blocks.size(), (1000 + FragmentList::kBlockRoom - 1) / FragmentList::kBlockRoom);
  list.clear();
  EXPECT_EQ(list.size(), 0u);
  EXPECT_EQ(list.capacity(), 0u);
  EXPECT_TRUE(list.begin() == list.end());
  for (int k = 0; k < 900; ++k) list.push_back(numbered(5000 + k));
  list.publish();
  EXPECT_TRUE(holds(list, 5000, 900));
  for (std::size_t b = 0; b * FragmentList::kBlockRoom < 900; ++b)
    EXPECT_EQ(&*std::next(list.begin(), static_cast<std::ptrdiff_t>(b * FragmentList::kBlockRoom)), blocks[b])
        << "block " << b;
}

// Lists whose last block is exactly full, or one past it, read back whole, after a clear too.
TEST(FragmentList, AListEndsWhereItsLastBlockDoes) {
  constexpr int kRoom = static_cast<int>(FragmentList::kBlockRoom);
  for (int n : {kRoom - 1, kRoom, kRoom + 1, 2 * kRoom, 2 * kRoom + 1}) {
    FragmentList list;
    for (int round = 0; round < 2; ++round) {
      list.clear();
      for (int k = 0; k < n; ++k) list.push_back(numbered(1000 * round + k));
      list.publish();
      EXPECT_TRUE(holds(list, 1000 * round, n)) << n << " fragments, round " << round;
      EXPECT_EQ(std::distance(list.begin(), list.end()), n);
    }
  }
}

// A list moved onto gives its own blocks back first; a list gives its blocks back as it goes.
TEST(FragmentList, AMoveOntoAListAndItsEndGiveItsBlocksBack) {
  FragmentList a, b;
  for (int k = 0; k < 10; ++k) a.push_back(numbered(k));
  for (int k = 0; k < 10; ++k) b.push_back(numbered(100 + k));
  a.publish(), b.publish();
  const Fragment* b_block = &*b.begin();
  b = std::move(a);  // b's block goes back to the pool, the next taken
  EXPECT_TRUE(holds(b, 0, 10));
  FragmentList c;
  c.push_back(numbered(7));
  c.publish();
  EXPECT_EQ(&*c.begin(), b_block);
  FragmentList& same = b;
  b = std::move(same);  // onto itself: nothing changes
  EXPECT_TRUE(holds(b, 0, 10));
  const Fragment* c_block = &*c.begin();
  {
    FragmentList gone(std::move(c));
  }
  FragmentList d;
  d.push_back(numbered(8));
  EXPECT_EQ(&*d.begin(), c_block);
}

// As the two-thread path uses the pool: lists filled on helper threads while the caller reads
// and clears others, so blocks go back on one thread and are taken on another (for the
// ThreadSanitizer leg, which sees whether the pool orders them).
TEST(FragmentList, BlocksGoBackOnOneThreadAndAreTakenOnAnother) {
  constexpr int kLists = 64, kEach = 600;
  std::vector<FragmentList> lists(kLists);
  std::atomic<int> filled{0};
  std::vector<std::atomic<bool>> ready(kLists);
  std::vector<std::thread> writers;
  for (int w = 0; w < 2; ++w)
    writers.emplace_back([&, w] {
      for (int l = w; l < kLists; l += 2) {
        for (int k = 0; k < kEach; ++k) lists[static_cast<std::size_t>(l)].push_back(numbered(l * kEach + k));
        lists[static_cast<std::size_t>(l)].publish();
        ready[static_cast<std::size_t>(l)].store(true, std::memory_order_release);
        ++filled;
      }
    });
  int read = 0;
  for (int l = 0; l < kLists; ++l) {
    while (!ready[static_cast<std::size_t>(l)].load(std::memory_order_acquire)) std::this_thread::yield();
    read += holds(lists[static_cast<std::size_t>(l)], l * kEach, kEach) ? 1 : 0;
    lists[static_cast<std::size_t>(l)].clear();  // its blocks back, while the writers take others
  }
  for (std::thread& t : writers) t.join();
  EXPECT_EQ(read, kLists);
  EXPECT_EQ(filled.load(), kLists);
}

// A list pushed to since it was last published says so, and the forecast refuses it
// (renderer/band_renderer.cpp); a Publisher publishes it as it goes, also when the writing throws.
TEST(FragmentList, SaysWhetherItsFragmentsArePublished) {
  FragmentList list;
  EXPECT_TRUE(list.published());
  list.push_back(numbered(1));
  EXPECT_FALSE(list.published());
  list.publish();
  EXPECT_TRUE(list.published());
  try {
    const FragmentList::Publisher published(list);
    list.push_back(numbered(2));
    throw std::runtime_error("the subdivision failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(list.published());
  EXPECT_TRUE(holds(list, 1, 2));
}

TEST(FragmentList, AMovedFromListIsEmpty) {
  FragmentList list;
  for (int k = 0; k < 300; ++k) list.push_back(numbered(k));
  FragmentList moved(std::move(list));
  moved.publish();
  EXPECT_TRUE(holds(moved, 0, 300));
  EXPECT_EQ(list.size(), 0u);  // what a move leaves is the point
  EXPECT_EQ(list.capacity(), 0u);
  list.push_back(numbered(7));  // and usable again
  list.publish();
  EXPECT_TRUE(holds(list, 7, 1));
}

// As the two-thread path uses it: filled and published on one thread, acquired and read on
// another, again and again in the same room. (The fence itself cannot be seen here: the stores
// reach memory long before the reader looks. What the reader can check is published().)
TEST(FragmentList, WhatOneThreadPublishesAnotherReads) {
  FragmentList list;
  std::atomic<int> round{0};  // odd: being read
  constexpr int kRounds = 50, kEach = 700;
  std::vector<char> seen(kRounds, 0);
  std::thread reader([&] {
    for (int r = 0; r < kRounds; ++r) {
      while (round.load(std::memory_order_acquire) != 2 * r + 1) std::this_thread::yield();
      seen[static_cast<std::size_t>(r)] = list.published() && holds(list, r * kEach, kEach) ? 1 : 0;
      round.store(2 * r + 2, std::memory_order_release);
    }
  });
  for (int r = 0; r < kRounds; ++r) {
    while (round.load(std::memory_order_acquire) != 2 * r) std::this_thread::yield();
    list.clear();
    for (int k = 0; k < kEach; ++k) list.push_back(numbered(r * kEach + k));
    list.publish();
    round.store(2 * r + 1, std::memory_order_release);
  }
  reader.join();
  for (int r = 0; r < kRounds; ++r) EXPECT_TRUE(seen[static_cast<std::size_t>(r)]) << "round " << r;
}

}  // namespace
}  // namespace fb76
