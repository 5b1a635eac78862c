// The bytes MPI ranks exchange (examples/common/ranks.h): every number back bit for bit, strings
// with any byte, and a short or forged message refused rather than read past its end; one rank
// without mpirun.
#include "examples/common/ranks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace blocksim {
namespace {

std::uint64_t Bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(Bytes, ReadBackWhatWasWrittenBitForBit) {
  const std::vector<double> values = {1.0 / 3, -0.0, std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::denorm_min()};
  const std::string text("a\0b\xff", 4);  // any byte, NUL included
  ByteWriter out;
  out.Put<std::int64_t>(-7);
  out.PutVector(values);
  out.PutString(text);
  out.PutString("");
  out.Put<std::uint8_t>(1);
  EXPECT_EQ(out.bytes().size(), 8 + (8 + 5 * 8) + (8 + 4) + 8 + 1);

  ByteReader in(out.bytes());
  EXPECT_EQ(in.Get<std::int64_t>(), -7);
  const std::vector<double> back = in.GetVector<double>();
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(Bits(back[i]), Bits(values[i])) << i;
  EXPECT_EQ(in.GetString(), text);
  EXPECT_EQ(in.GetString(), "");
  EXPECT_EQ(in.Get<std::uint8_t>(), 1);
}

TEST(Bytes, AShortOrForgedMessageIsRefused) {
  ByteWriter out;
  out.PutVector(std::vector<double>{1, 2, 3});
  const std::string whole = out.bytes();
  for (std::size_t cut = 0; cut < whole.size(); ++cut) {  // every truncation
    const std::string part = whole.substr(0, cut);
    ByteReader in(part);
    EXPECT_THROW(in.GetVector<double>(), std::runtime_error) << cut;
  }
  ByteWriter forged;  // a count no message could hold: refused before anything is allocated
  forged.Put<std::uint64_t>(std::numeric_limits<std::uint64_t>::max() / 2);
  const std::string bytes = forged.bytes();
  ByteReader in(bytes);
  EXPECT_THROW(in.GetString(), std::runtime_error);
  ByteReader empty_in(std::string{});  // nothing to read
  EXPECT_THROW(empty_in.Get<double>(), std::runtime_error);
}

// Without mpirun (as here) the program is one rank; its status is its own.
TEST(Ranks, WithoutMpirunTheProgramIsOneRank) {
  char name[] = "ranks_test";
  char* argv[] = {name, nullptr};
  Ranks seen;
  seen.rank = -1;
  const int status = RunOnRanks(1, argv, [&](int argc, char**, const Ranks& ranks) {
    EXPECT_EQ(argc, 1);
    seen = ranks;
    return 3;
  });
  EXPECT_EQ(status, 3);
  EXPECT_FALSE(seen.mpi);
  EXPECT_EQ(seen.rank, 0);
  EXPECT_EQ(seen.size, 1);
  EXPECT_TRUE(seen.owner());
  EXPECT_EQ(seen.ErrorPrefix(), "");
  EXPECT_EQ(ShareStatus(seen, 2), 2);
  Ranks other;
  other.rank = 3;
  EXPECT_EQ(other.ErrorPrefix(), "rank 3: ");
}

}  // namespace
}  // namespace blocksim
