#include "core/ArgumentParser.hpp"

#include "core/Dictionary.hpp"
#include "core/StaleTemporaryFiles.hpp"
#include "core/Version.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <unistd.h>

namespace periSlide {

ArgumentParser::ArgumentParser(std::string application, std::string description)
    : application_(std::move(application)), description_(std::move(description))
{
    addOption("case", "DIR", "the case folder (default: the current folder)");
}

void ArgumentParser::addOption(const std::string& name, const std::string& argName, const std::string& help)
{
    if (!options_.count(name)) order_.push_back(name);
    options_[name] = {argName, help};
}

void ArgumentParser::addBoolOption(const std::string& name, const std::string& help) { addOption(name, "", help); }

void ArgumentParser::addDictOption(const std::string& defaultName)
{
    defaultDict_ = defaultName;
    addOption("dict", "FILE", "read this dictionary instead of system/" + defaultName);
}

void ArgumentParser::addTimeOptions()
{
    addOption("time", "RANGES", "only these times, e.g. 0.5, 0.5:2, :2, 1,2,3 (to half a step; none matching: an error)");
    addBoolOption("latestTime", "only the latest time directory");
    addBoolOption("noZero", "leave out the 0 time directory");
}

void ArgumentParser::addArgument(const std::string& name, const std::string& help) { arguments_.push_back({name, help}); }

void ArgumentParser::allowExtraArguments(const std::string& name, const std::string& help) { extra_ = {name, help}; }

void ArgumentParser::parse(int argc, char** argv)
{
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "-help" || a == "--help" || a == "-h") {
            printUsage(std::cout);
            std::exit(0);
        }
        if (a == "-version" || a == "--version") {
            std::cout << application_ << " (PeriSlide " << versionString() << ")\n";
            std::exit(0);
        }
        if (a.size() > 1 && a[0] == '-' && !isNumber(a)) {
            std::string name = a.substr(a[1] == '-' ? 2 : 1);
            auto it = options_.find(name);
            if (it == options_.end()) {
                std::vector<std::string> names(order_.begin(), order_.end());
                std::string msg = application_ + ": unknown option '" + a + "'";
                std::string guess = closestMatch(name, names);
                if (!guess.empty()) msg += "; did you mean '-" + guess + "'?";
                msg += " (see " + application_ + " -help)";
                throw Error(msg);
            }
            if (it->second.argName.empty()) {
                values_[name] = "";
            } else {
                if (i + 1 >= argc) throw Error(application_ + ": option '" + a + "' needs a value " + it->second.argName);
                values_[name] = argv[++i];
            }
            continue;
        }
        positional_.push_back(a);
    }
    if (positional_.size() < arguments_.size()) {
        std::string msg = application_ + ": missing argument";
        for (std::size_t i = positional_.size(); i < arguments_.size(); ++i) msg += " " + arguments_[i].first;
        throw Error(msg + " (see " + application_ + " -help)");
    }
    if (positional_.size() > arguments_.size() && extra_.first.empty())
        throw Error(application_ + ": unexpected argument '" + positional_[arguments_.size()] + "' (see " + application_ + " -help)");
    if (found("case")) case_ = option("case");
    if (!std::filesystem::is_directory(case_)) throw Error(application_ + ": the case folder '" + case_.string() + "' does not exist");
    if (found("time")) (void)TimeSelection::parse(option("time")); // report a bad -time now
}

bool ArgumentParser::found(const std::string& name) const { return values_.count(name) > 0; }

std::string ArgumentParser::option(const std::string& name) const
{
    auto it = values_.find(name);
    if (it == values_.end()) throw Error(application_ + ": option -" + name + " is required here");
    return it->second;
}

std::string ArgumentParser::optionOrDefault(const std::string& name, const std::string& fallback) const
{
    return found(name) ? option(name) : fallback;
}

double ArgumentParser::optionDouble(const std::string& name) const
{
    std::string s = option(name);
    Value v;
    v.kind = isNumber(s) ? Value::Kind::Number : Value::Kind::Word;
    v.text = s;
    v.where = {"command line"};
    return ValueConverter<double>::from(v, "option -" + name);
}

long ArgumentParser::optionInteger(const std::string& name) const
{
    std::string s = option(name);
    Value v;
    v.kind = isNumber(s) ? Value::Kind::Number : Value::Kind::Word;
    v.text = s;
    v.where = {"command line"};
    return ValueConverter<long>::from(v, "option -" + name);
}

std::filesystem::path ArgumentParser::dictPath() const
{
    if (found("dict")) return option("dict");
    return case_ / "system" / defaultDict_;
}

TimeSelectOptions ArgumentParser::timeOptions() const
{
    TimeSelectOptions o;
    if (found("time")) o.times = TimeSelection::parse(option("time"));
    o.latestTime = found("latestTime");
    o.noZero = found("noZero");
    return o;
}

void ArgumentParser::printUsage(std::ostream& os) const
{
    os << "\nUsage: " << application_ << " [OPTIONS]";
    for (const auto& a : arguments_) os << " <" << a.first << ">";
    if (!extra_.first.empty()) os << " [" << extra_.first << " ...]";
    os << "\n\n" << description_ << "\n\n";
    if (!arguments_.empty() || !extra_.first.empty()) {
        os << "Arguments:\n";
        for (const auto& a : arguments_) os << "  " << std::left << std::setw(22) << ("<" + a.first + ">") << a.second << "\n";
        if (!extra_.first.empty()) os << "  " << std::left << std::setw(22) << ("[" + extra_.first + " ...]") << extra_.second << "\n";
        os << "\n";
    }
    os << "Options:\n";
    for (const auto& name : order_) {
        const Option& o = options_.at(name);
        std::string flag = "-" + name + (o.argName.empty() ? "" : " " + o.argName);
        os << "  " << std::left << std::setw(22) << flag << o.help << "\n";
    }
    os << "  " << std::left << std::setw(22) << "-help" << "print this usage and exit\n";
    os << "  " << std::left << std::setw(22) << "-version" << "print the version and exit\n\n";
}

void ArgumentParser::printBanner(std::ostream& os) const
{
    char host[256] = "unknown";
    ::gethostname(host, sizeof(host) - 1);
    std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    ::localtime_r(&now, &tm);
    std::error_code ec;
    auto absCase = std::filesystem::weakly_canonical(case_, ec);
    os << "/*---------------------------------------------------------------------------*\\\n"
       << "| PeriSlide " << std::left << std::setw(66) << versionString() << "|\n"
       << "| Earthquake-triggered landslides with non-ordinary state-based peridynamics |\n"
       << "\\*---------------------------------------------------------------------------*/\n"
       << "Application : " << application_ << "\n"
       << "Case        : " << (ec ? case_.string() : absCase.string()) << "\n"
       << "Date        : " << std::put_time(&tm, "%Y-%m-%d %H:%M:%S") << "\n"
       << "Host        : " << host << "\n"
       << "PID         : " << ::getpid() << "\n\n";
    // Every application starts here, after its case is known: what a killed writer left goes.
    if (removeStaleTemporaryFiles(case_, os) > 0) os << "\n";
}

} // namespace periSlide
