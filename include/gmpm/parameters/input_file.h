#ifndef gmpm_parameters_input_file_h
#define gmpm_parameters_input_file_h

#include <cstddef>
#include <string>

namespace gmpm
{
  namespace parameters
  {
    /** Largest parameter file (and included file) read, in bytes. */
    constexpr std::size_t max_input_file_size = 1 << 20;

    /**
     * Check a parameter file before ParameterHandler reads it, so that a
     * mistake gets a message instead of a crash, a hang or a silently
     * ignored line: the file and every file it includes ('include FILE')
     * must be a regular file of at most max_input_file_size bytes; no file
     * may include itself, directly or through others; no entry may be set
     * twice (the same 'Subsection/.../Name', also across included files:
     * ParameterHandler would keep the last value without a word); and the
     * file must set at least one entry. Throws ExcMessage naming the file,
     * the line and the entry.
     */
    void
    check_input_file(const std::string &filename);
  } // namespace parameters
} // namespace gmpm

#endif
