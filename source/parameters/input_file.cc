#include <gmpm/parameters/input_file.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace gmpm
{
  namespace parameters
  {
    namespace
    {
      using namespace dealii;

      /** @p text without leading and trailing blanks, inner runs of blanks
       *  replaced by one space. */
      std::string
      normalized(const std::string &text)
      {
        std::istringstream words(text);
        std::string        word, result;
        while (words >> word)
          result += (result.empty() ? "" : " ") + word;
        return result;
      }


      bool
      starts_with_keyword(const std::string &line,
                          const std::string &keyword,
                          std::string       &rest)
      {
        if (line.compare(0, keyword.size(), keyword) != 0 ||
            (line.size() > keyword.size() && line[keyword.size()] != ' ' &&
             line[keyword.size()] != '\t'))
          return false;
        rest = normalized(line.substr(keyword.size()));
        return true;
      }


      /** Reads a parameter file and the files it includes line by line as
       *  ParameterHandler does (comments from an unescaped '#' removed,
       *  lines ending in '\' joined) and checks them. */
      struct InputChecker
      {
        struct Place
        {
          std::string  file;
          unsigned int line;
        };

        std::map<std::string, Place> first_set;
        /** The files being read: name as given, canonical path. */
        std::vector<std::pair<std::string, std::string>> include_chain;
        std::vector<std::string>                         sections;
        unsigned int                                     n_set = 0;

        void
        check(const std::string &filename)
        {
          namespace fs = std::filesystem;
          std::error_code ec;
          AssertThrow(fs::exists(filename, ec),
                      ExcMessage("Cannot open the parameter file <" + filename +
                                 ">: it does not exist."));
          AssertThrow(fs::is_regular_file(filename, ec),
                      ExcMessage("The parameter file <" + filename +
                                 "> is not a regular file."));
          const auto size = fs::file_size(filename, ec);
          AssertThrow(!ec && size <= max_input_file_size,
                      ExcMessage("The parameter file <" + filename + "> has " +
                                 std::to_string(size) +
                                 " bytes, more than the " +
                                 std::to_string(max_input_file_size) +
                                 " bytes a parameter file may have."));
          const std::string canonical = fs::weakly_canonical(filename).string();
          for (const auto &open : include_chain)
            if (open.second == canonical)
              {
                std::string chain;
                for (const auto &file : include_chain)
                  chain += "<" + file.first + "> includes ";
                AssertThrow(false,
                            ExcMessage("A parameter file includes itself: " +
                                       chain + "<" + filename + ">."));
              }
          include_chain.emplace_back(filename, canonical);

          std::ifstream in(filename);
          AssertThrow(in.good(),
                      ExcMessage("Cannot open the parameter file <" + filename +
                                 ">."));
          std::string  raw, line;
          unsigned int line_number = 0, first_line = 0;
          while (std::getline(in, raw))
            {
              ++line_number;
              if (line.empty())
                first_line = line_number;
              const std::size_t end = raw.find_last_not_of(" \t\r");
              if (end != std::string::npos && raw[end] == '\\')
                {
                  line += raw.substr(0, end) + " ";
                  continue;
                }
              line += raw;
              scan(strip_comment(line), filename, first_line);
              line.clear();
            }
          scan(strip_comment(line), filename, first_line);
          include_chain.pop_back();
        }

        static std::string
        strip_comment(const std::string &line)
        {
          for (std::size_t i = 0; i < line.size(); ++i)
            if (line[i] == '#' && (i == 0 || line[i - 1] != '\\'))
              return normalized(line.substr(0, i));
          return normalized(line);
        }

        void
        scan(const std::string &line,
             const std::string &filename,
             const unsigned int line_number)
        {
          std::string rest;
          if (starts_with_keyword(line, "subsection", rest))
            sections.push_back(rest);
          else if (line == "end")
            {
              if (!sections.empty())
                sections.pop_back();
            }
          else if (starts_with_keyword(line, "include", rest))
            check(rest);
          else if (starts_with_keyword(line, "set", rest))
            {
              ++n_set;
              std::string key;
              for (const std::string &section : sections)
                key += section + "/";
              key += normalized(rest.substr(0, rest.find('=')));
              const auto known = first_set.find(key);
              if (known != first_set.end())
                AssertThrow(false,
                            ExcMessage(
                              "The entry '" + key + "' is set twice: line " +
                              std::to_string(known->second.line) + " of <" +
                              known->second.file + "> and line " +
                              std::to_string(line_number) + " of <" + filename +
                              ">. Remove one of them (only the last would "
                              "count)."));
              first_set.emplace(key, Place{filename, line_number});
            }
        }
      };
    } // namespace


    void
    check_input_file(const std::string &filename)
    {
      InputChecker checker;
      checker.check(filename);
      AssertThrow(checker.n_set > 0,
                  ExcMessage("The parameter file <" + filename +
                             "> sets no entry; every parameter would take "
                             "its default. 'gmpm --print-parameters' lists "
                             "them; the scenes in prm/ are examples."));
    }
  } // namespace parameters
} // namespace gmpm
