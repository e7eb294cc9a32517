// A test that needs ../shared skips without it — or fails, under MAGMPC_REQUIRE_SHARED (CI: .ci/run sets it,
// and the configure step refuses to run without the data; this covers data removed after configuring).
#pragma once

#include <gtest/gtest.h>

#ifdef MAGMPC_REQUIRE_SHARED
#define MAGMPC_SKIP_WITHOUT_SHARED() GTEST_FAIL() << "MAGMPC_REQUIRE_SHARED: "
#else
#define MAGMPC_SKIP_WITHOUT_SHARED() GTEST_SKIP()
#endif
