// The shot hash is 64-bit FNV-1a as published (the reference test vectors), as 16 hex digits.
#include "io/file_hash.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

TEST(FileHash, IsFnv1a64OfTheBytes) {
    EXPECT_EQ(bytes_hash(""), "cbf29ce484222325");
    EXPECT_EQ(bytes_hash("a"), "af63dc4c8601ec8c");
    EXPECT_EQ(bytes_hash("foobar"), "85944171f73967e8");
    EXPECT_EQ(bytes_hash(std::string("\0", 1)), "af63bd4c8601b7df");  // every byte counts, NUL too
}

}  // namespace
}  // namespace kao
