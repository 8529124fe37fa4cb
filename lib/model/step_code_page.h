// The code pages a STEP file's names may be written in besides STEP's own escapes (`\X2\` ...):
// some CAD systems write product names in the local code page (the MG17 gearbox's "Φ10Circlip"
// arrives as "¦µ10Circlip" read as UTF-8: its bytes are GB2312). OpenCASCADE decodes them when
// told which (its "read.step.codepage"); apart's names for them, and OpenCASCADE's. Header only,
// without OpenCASCADE, so that option parsing can check a name in builds without STEP support.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>

namespace apart {

inline constexpr std::array<std::pair<const char*, const char*>, 21> kStepCodePages{{
    {"utf8", "UTF8"},           {"gb", "GB"},               {"sjis", "SJIS"},           {"euc", "EUC"},
    {"cp1250", "CP1250"},       {"cp1251", "CP1251"},       {"cp1252", "CP1252"},       {"cp1253", "CP1253"},
    {"cp1254", "CP1254"},       {"cp1255", "CP1255"},       {"cp1256", "CP1256"},       {"cp1257", "CP1257"},
    {"cp1258", "CP1258"},       {"iso8859-1", "iso8859-1"}, {"iso8859-2", "iso8859-2"}, {"iso8859-3", "iso8859-3"},
    {"iso8859-4", "iso8859-4"}, {"iso8859-5", "iso8859-5"}, {"iso8859-6", "iso8859-6"}, {"iso8859-7", "iso8859-7"},
    {"iso8859-8", "iso8859-8"},
}};

// OpenCASCADE's name for one of apart's (as listed above), if it is one.
inline std::optional<std::string> opencascade_code_page(const std::string& name) {
  for (const auto& [ours, theirs] : kStepCodePages)
    if (name == ours) return std::string(theirs);
  return std::nullopt;
}

inline std::string step_code_page_names() {
  std::string out;
  for (const auto& [ours, theirs] : kStepCodePages) out += (out.empty() ? "" : ", ") + std::string(ours);
  return out;
}

}  // namespace apart
