#include <gmpm/io/collective_check.h>
#include <gmpm/io/output_directory.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>

namespace gmpm
{
  using namespace dealii;

  namespace
  {
    namespace fs = std::filesystem;

    const std::regex frame_file(
      R"((particles|grid)-(\d+)(\.\d+)?\.(vtu|pvtu|h5)|stress_histogram\.(\d+)(\.csv|_summary\.txt))");
    const std::regex checkpoint_file(R"(checkpoint-(\d+)\.h5(\.tmp)?)");

    /** The checkpoints of @p directory by step (a .tmp file is step -1). */
    std::multimap<long long, fs::path>
    checkpoints(const std::string &directory)
    {
      std::multimap<long long, fs::path> found;
      std::smatch                        match;
      for (const auto &entry : fs::directory_iterator(directory))
        {
          const std::string name = entry.path().filename().string();
          if (std::regex_match(name, match, checkpoint_file))
            found.emplace(match[2].matched ? -1 : std::stoll(match[1]),
                          entry.path());
        }
      return found;
    }
  } // namespace


  void
  prepare_output_directory(const std::string                &directory,
                           const unsigned int                first_stale_frame,
                           const std::optional<unsigned int> resumed_step,
                           const MPI_Comm                    communicator)
  {
    std::string failure;
    if (Utilities::MPI::this_mpi_process(communicator) == 0)
      try
        {
          fs::create_directories(directory);
        }
      catch (const fs::filesystem_error &e)
        {
          failure = "Cannot create the output directory <" + directory +
                    "> ('Output/Directory'): " + e.code().message() + ".";
        }
    collective_check(failure, communicator);
    if (Utilities::MPI::this_mpi_process(communicator) == 0)
      try
        {
          const std::string probe = directory + "/.gmpm-write-test";
          {
            std::ofstream out(probe);
            out << "gmpm" << std::flush;
            if (!out)
              failure = "The output directory <" + directory +
                        "> ('Output/Directory') is not writable.";
          }
          fs::remove(probe);
          std::smatch match;
          for (const auto &entry : fs::directory_iterator(directory))
            {
              const std::string name = entry.path().filename().string();
              if (std::regex_match(name, match, frame_file))
                {
                  const std::string number =
                    match[2].matched ? match[2].str() : match[5].str();
                  if (std::stoul(number) >= first_stale_frame)
                    fs::remove(entry.path());
                }
            }
          if (first_stale_frame == 0)
            for (const char *name :
                 {"/stress_histogram_accumulated.csv",
                  "/stress_histogram_accumulated_summary.txt"})
              fs::remove(directory + name);
          for (const auto &[step, path] : checkpoints(directory))
            if (!resumed_step || step < 0 || step > *resumed_step)
              fs::remove(path);
        }
      catch (const fs::filesystem_error &e)
        {
          failure = "Cannot remove the output of an earlier run in <" +
                    directory +
                    "> ('Output/Directory'): " + e.code().message() + ".";
        }
    collective_check(failure, communicator);
  }


  std::string
  checkpoint_name(const std::string &directory, const unsigned int step)
  {
    std::ostringstream name;
    name << directory << "/checkpoint-" << std::setw(7) << std::setfill('0')
         << step << ".h5";
    return name.str();
  }


  void
  remove_old_checkpoints(const std::string &directory,
                         const unsigned int keep,
                         const MPI_Comm     communicator)
  {
    std::string failure;
    if (Utilities::MPI::this_mpi_process(communicator) == 0)
      try
        {
          const auto   found = checkpoints(directory);
          unsigned int n     = 0;
          for (const auto &entry : found)
            n += entry.first >= 0;
          for (const auto &[step, path] : found)
            if (step >= 0 && n-- > keep)
              fs::remove(path);
        }
      catch (const fs::filesystem_error &e)
        {
          failure = "Cannot remove an old checkpoint in <" + directory +
                    ">: " + e.code().message() + ".";
        }
    collective_check(failure, communicator);
  }
} // namespace gmpm
