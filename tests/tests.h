#ifndef gmpm_tests_tests_h
#define gmpm_tests_tests_h

// Helpers for gmpm's deal.II-style tests: each test writes to the file
// "output" through deallog; ctest compares it with NAME.output by numdiff.

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <string>

using namespace dealii;

/** The file deallog writes to. */
inline std::ofstream &
deallog_file()
{
  static std::ofstream file;
  return file;
}

/** Attach deallog to "output" with @p precision significant digits. */
inline void
initlog(const unsigned int precision = 6)
{
  deallog_file().open("output");
  deallog_file() << std::setprecision(precision);
  deallog.attach(deallog_file(), false);
  deallog.depth_console(0);
}

/**
 * For MPI tests: rank 0 logs to "output", the other ranks log nowhere, so
 * the output is the same for any number of ranks. Keeps MPI initialised.
 */
struct MPILogInit
{
  MPILogInit(int &argc, char **&argv, const unsigned int precision = 6)
    : mpi(argc, argv, 1)
  {
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      initlog(precision);
    else
      deallog.depth_file(0);
  }

  Utilities::MPI::MPI_InitFinalize mpi;
};

/** Write @p text to the file @p name (a .prm built by a test). */
inline void
write_file(const std::string &name, const std::string &text)
{
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ofstream out(name);
      out << text;
    }
  MPI_Barrier(MPI_COMM_WORLD);
}

/** "yes"/"no" for a bound check, so outputs do not print round-off. */
inline std::string
check(const bool condition)
{
  return condition ? "yes" : "NO";
}

/**
 * The "Additional information" of a deal.II exception (the ExcMessage text)
 * on one line: deal.II wraps it over indented lines.
 */
inline std::string
exception_text(const ExceptionBase &e)
{
  std::string       what   = e.what();
  const std::string header = "Additional information:";
  const std::size_t start  = what.find(header);
  if (start != std::string::npos)
    what = what.substr(start + header.size());
  for (const std::string end : {"Stacktrace:", "----------"})
    if (what.find(end) != std::string::npos)
      what = what.substr(0, what.find(end));
  std::string text;
  for (const char c : what)
    if (std::isspace(static_cast<unsigned char>(c)))
      {
        if (!text.empty() && text.back() != ' ')
          text += ' ';
      }
    else
      text += c;
  if (!text.empty() && text.back() == ' ')
    text.pop_back();
  return text;
}

#endif
