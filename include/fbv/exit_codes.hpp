// Exit codes of every fbverify command (documented in docs/cli.md).
#pragma once

namespace fbv::exit_code {
inline constexpr int kSuccess = 0;       // also: verdict "certified"
inline constexpr int kNotCertified = 1;  // a sufficient condition is violated for sure
inline constexpr int kInconclusive = 2;  // bounds too loose or budget exhausted
inline constexpr int kBadInput = 3;      // unreadable/malformed input, wrong sizes, NaN, ...
inline constexpr int kInternal = 4;      // a bug or a broken floating-point environment
// `check`: the certificate does not replay (stale inputs, or a claim the replay contradicts).
inline constexpr int kCertificateRejected = 5;
}  // namespace fbv::exit_code
