// The main() of a bundle of Qt Test suites (suitebundle.h): `BUNDLE SUITE [Qt Test options]`
// runs one suite exactly as its own executable would, with SUITE taken out of the arguments.

#include "suitebundle.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace failurespot::suitebundle {

namespace {

std::map<std::string, SuiteMain> &suites()
{
    static std::map<std::string, SuiteMain> registered;
    return registered;
}

std::string suiteName(const char *sourceFile)
{
    std::string name(sourceFile);
    const size_t slash = name.find_last_of("/\\");
    if (slash != std::string::npos)
        name.erase(0, slash + 1);
    const size_t dot = name.rfind('.');
    if (dot != std::string::npos)
        name.erase(dot);
    return name;
}

} // namespace

bool registerSuite(const char *sourceFile, SuiteMain main)
{
    const std::string name = suiteName(sourceFile);
    if (!suites().emplace(name, main).second) {
        std::fprintf(stderr, "suite bundle: two suites named %s\n", name.c_str());
        std::abort();
    }
    return true;
}

} // namespace failurespot::suitebundle

int main(int argc, char *argv[])
{
    using failurespot::suitebundle::suites;
    const auto found = argc >= 2 ? suites().find(argv[1]) : suites().end();
    if (found == suites().end()) {
        std::fprintf(stderr, "usage: %s SUITE [Qt Test options]\n%s suites in this executable:\n", argv[0],
                     argc >= 2 ? "no such suite; the" : "the");
        for (const auto &[name, main] : suites())
            std::fprintf(stderr, "  %s\n", name.c_str());
        return 2;
    }
    // Qt Test reads argv[0] as the program and the rest as its options.
    std::vector<char *> arguments{argv[0]};
    arguments.insert(arguments.end(), argv + 2, argv + argc);
    arguments.push_back(nullptr);
    return found->second(argc - 1, arguments.data());
}
