#pragma once
// Writes a whole file atomically: the text goes to NAME.tmp, which is then renamed over NAME, so a
// reader (or a crash) sees either the old or the new file, never half of one.
#include <string>

namespace sdpd {

// The temporary name under which a file is written before replaceFile moves it into place (the same
// directory, so that the rename is atomic).
std::string temporaryPath(const std::string& path);

// Moves the finished file `tmp` onto `path` with rename(2), which is atomic. With `sync`, the data
// of `tmp` are flushed to the disk first (fsync) and the directory afterwards, so that the new file
// also survives a power cut or a kernel crash, not just a killed process.
void replaceFile(const std::string& tmp, const std::string& path, bool sync);

void writeFileAtomically(const std::string& path, const std::string& text, bool sync = false);

// Creates the directory `dir` and its parents. An error is an IoError "NAME: cannot create WHAT:
// REASON" (std::filesystem's own message names neither the option nor the role of the directory).
void createDirectories(const std::string& dir, const std::string& name, const std::string& what);

}  // namespace sdpd
