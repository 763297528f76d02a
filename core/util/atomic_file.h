#pragma once
// Writing a file so that readers never see it half-written: the text goes to a temporary file beside the
// target (unique per process and call), is flushed, then renamed over the target. On any failure the temporary
// file is removed, the target is left as it was, and InputError(path, fault) is thrown.
#include <string>

namespace stylevo {

void writeFileAtomically(const std::string& path, const std::string& text);

} // namespace stylevo
