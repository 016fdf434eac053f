// fitcorr's text outputs (tables, SVG figures, CSV beside them) go through one writer.
#pragma once
#include <fstream>
#include <string>

namespace fitcorr {

// Writes text to path through a temporary file and a rename, and checks the close (where a full
// disk or a file size limit shows for the last buffer): path holds all of text, or what it held
// before, never a half-written file. Throws std::runtime_error naming the path otherwise.
void write_text_file(const std::string &path, const std::string &text);

// Opens a text input (fix ave/time output, hstop_driver.sh's results). A folder is said as one
// (it opened, read as empty, and was called a file without a header); a FIFO or device is read as
// a stream, as cat reads it (process substitution, <(...), is one). Throws std::runtime_error
// naming the path and why otherwise.
std::ifstream open_text_input(const std::string &path);

}  // namespace fitcorr
