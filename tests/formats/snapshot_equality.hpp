#pragma once
// Whether two snapshots are the same to the bit: the check of every test that writes a snapshot
// and reads it back (the file format's and the re-rendering's).
#include "sim/snapshot.hpp"

namespace rootdem::test {

// GoogleTest failures for every field of `b` that differs from `a`'s.
void expect_same_snapshot(const Snapshot& a, const Snapshot& b);

}  // namespace rootdem::test
