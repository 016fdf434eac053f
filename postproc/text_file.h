// fitcorr's text outputs (tables, SVG figures, CSV beside them) go through one writer.
#pragma once
#include <string>

namespace fitcorr {

// Writes text to path through a temporary file and a rename, and checks the close (where a full
// disk or a file size limit shows for the last buffer): path holds all of text, or what it held
// before, never a half-written file. Throws std::runtime_error naming the path otherwise.
void write_text_file(const std::string &path, const std::string &text);

}  // namespace fitcorr
