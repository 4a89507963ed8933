// The messages about argv that replace CLI11's: the first word, unknown options, empty values.
#include "cli/command_line_messages.h"

#include <algorithm>

#include "base/errors.h"
#include "base/parse.h"

namespace onlab {

namespace {

std::string subcommand_names(const Subcommands& subs)
{
    std::string known;
    for (const auto& [command, sub] : subs)
        known += (known.empty() ? "" : ", ") + sub->get_name();
    return known;
}

} // namespace

void refuse_bad_first_word(int argc, const char* const* argv, const Subcommands& subs)
{
    const std::string known = subcommand_names(subs);
    if (argc <= 1)
        throw UsageError("a subcommand is required, one of: " + known +
                         " (onlab --help says what each does)");
    const std::string first = argv[1];
    if (first == "--version" && argc > 2)
        throw UsageError("--version takes nothing after it (got '" + printable(argv[2]) + "')");
    if (first == "-h" || first == "--help" || first == "--version")
        return;
    std::vector<std::string> names;
    for (const auto& [command, sub] : subs)
        names.push_back(sub->get_name());
    if (first[0] == '-')
        throw UsageError("unknown option '" + printable(first) +
                         "' before the subcommand (onlab itself takes --help and --version; the "
                         "subcommands: " +
                         known + ")");
    if (std::find(names.begin(), names.end(), first) == names.end())
        throw UsageError("unknown subcommand '" + printable(first) + "'" +
                         did_you_mean(first, names) + " (known: " + known + ")");
}

std::string explain_extras(int argc, const char* const* argv, const Subcommands& subs,
                           const std::string& fallback)
{
    const CLI::App* sub = nullptr;
    for (const auto& [command, s] : subs)
        if (s->get_name() == argv[1])
            sub = s;
    if (sub == nullptr)
        return fallback;
    std::vector<std::string> names;
    for (const CLI::Option* o : sub->get_options())
        for (const std::string& l : o->get_lnames())
            names.push_back("--" + l);
    const std::string of = " of " + sub->get_name();
    for (int k = 2; k < argc; ++k) {
        const std::string word = argv[k];
        if (word == "--")
            break;
        if (word.size() < 2 || word[0] != '-')
            return "unexpected argument '" + printable(word) + "'" + of +
                   " (each value follows its option: --option VALUE)";
        const std::string name = word.substr(0, word.find('='));
        const CLI::Option* option = sub->get_option_no_throw(name);
        if (option == nullptr)
            return "unknown option '" + printable(name) + "'" + of + did_you_mean(name, names) +
                   " (onlab " + sub->get_name() + " --help lists them)";
        if (option->get_expected_min() > 0 && name.size() == word.size())
            ++k; // its value, whatever it looks like ("--sigmas -1" is a bad value, not option)
    }
    return fallback;
}

void refuse_empty_values(const CLI::App& app)
{
    for (const CLI::App* sub : app.get_subcommands())
        for (const CLI::Option* option : sub->get_options())
            if (option->count() > 0 && option->get_expected_min() > 0)
                for (const std::string& value : option->results())
                    if (value.empty())
                        throw UsageError(option->get_name() + " '': an empty value");
}

} // namespace onlab
