// SPDX-License-Identifier: MIT
/*! \file CliSupport.hpp
    \brief Shared pieces of the `fluidise` subcommands: error kinds mapped to exit codes, option
    pre-processing and atomic output files. */
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "LayerBinning.hpp"
#include "export/StagedFiles.hpp"

namespace cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInput = 1; //!< bad input: unreadable or inconsistent file, failed computation
inline constexpr int kExitUsage = 2; //!< bad command line

//! A command-line mistake (exit 2).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! A problem with the input data (exit 1).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

//! The arguments after the subcommand name, with each `--name v1 .. vN` of \p multi (option name,
//! value count) folded into a single `--name=v1 .. vN` token, so that negative numbers are values.
//! Throws UsageError when fewer than N values follow.
std::vector<std::string> foldMultiValues(int argc, char** argv, const std::vector<std::pair<std::string, int>>& multi);

//! Parses \p args against \p desc, collecting the positional arguments as a vector<string> under the
//! name \p positional. Returns false (after printing \p desc) when --help was given.
bool parseCommandLine(const std::vector<std::string>& args, const boost::program_options::options_description& desc,
                      const char* positional, boost::program_options::variables_map& vm);

//! Parses exactly \p n whitespace-separated finite numbers of option \p name. Throws UsageError.
std::vector<double> parseNumbers(const std::string& name, const std::string& text, std::size_t n);

//! Adds the layer options shared by `analyse` and `export` to \p desc: --layers, --axis, --z-range
//! (two values: fold them with foldMultiValues), --exclude-bottom.
void addLayerOptions(boost::program_options::options_description& desc);
//! The slab parameters from those options. Throws UsageError naming the option.
analysis::LayerBinning::Params layerParams(const boost::program_options::variables_map& vm);

//! Writes \p path atomically: \p write fills a temporary file in the same folder, which is then
//! renamed over \p path; on any failure the temporary is removed and \p path is untouched.
//! Throws InputError naming the file when it cannot be written.
void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

//! All-or-nothing output of several files (the library's, whose errors name the file).
using StagedFiles = analysis::StagedFiles;

//! Runs a subcommand body, printing "fluidise <cmd>: <message>" on stderr and mapping the error kind
//! to the exit code (UsageError 2; InputError, snapshot/import errors, std::exception 1).
int guarded(const std::string& command, const std::function<int()>& body);

int runAnalyse(int argc, char** argv); //!< `fluidise analyse`
int runInfo(int argc, char** argv);    //!< `fluidise info`
int runConvert(int argc, char** argv); //!< `fluidise convert`
int runExport(int argc, char** argv);  //!< `fluidise export`

} // namespace cli
