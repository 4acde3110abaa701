#pragma once
/// @file
/// Test support (Catch2): two output folders hold the same named files, byte for byte.

#include <catch2/catch.hpp>

#include <filesystem>
#include <initializer_list>

#include "dcmstress/test/cli_runner.hpp"

namespace dcmstress::test {

/// Requires each of `names` to exist in `a` and to equal its namesake in `b`.
inline void require_same_files(const std::filesystem::path& a, const std::filesystem::path& b,
                               std::initializer_list<const char*> names) {
  for (const char* name : names) {
    INFO(name);
    REQUIRE(std::filesystem::exists(a / name));
    CHECK(read_file(a / name) == read_file(b / name));
  }
}

}  // namespace dcmstress::test
