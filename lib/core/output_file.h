// Writing an output file whole, with the checks every writer needs: the parent folders are made,
// the text goes to a temporary file beside PATH that is renamed over it only when every byte is
// on disk, so a full disk or a killed run never leaves a half-written table or page behind.
// Errors are InputErrors naming the file, `what` it is ("plan", "picture", ...) and the system's
// reason ("No space left on device", "Permission denied"). Paths that are not regular files
// (/dev/stdout, a pipe) are written in place.
#pragma once

#include <string>
#include <string_view>

namespace apart {

void write_output_file(const std::string& path, std::string_view text, const std::string& what);

// Why `name` cannot be one folder or file name inside an output folder (empty when it can): empty,
// "." or "..", a path separator, a control character. Names from configs and files are data.
std::string unsafe_folder_name(std::string_view name);

// `text` as one file name: path separators, control characters and a leading '.' become '_'
// ("" becomes "-"), so that a name from a file can never reach outside its folder.
std::string safe_file_name(std::string_view text);

// Makes DIR and its parents (nothing if it exists); an InputError with the system's reason if not.
void make_output_folder(const std::string& dir, const std::string& what);

}  // namespace apart
