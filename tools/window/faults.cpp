#include "window/faults.h"
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include "cli_args.h"

namespace tp3w {
namespace {

// A whole positive decimal number, or 0 when text is not one.
unsigned long long positive(const std::string& text) {
    unsigned long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc() && end == text.data() + text.size() ? v : 0;
}

}  // namespace

Faults parseFaults(const std::string& list) {
    Faults f;
    size_t start = 0;
    while (start <= list.size()) {
        const size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        start = comma + 1;
        if (item.empty()) continue;
        const auto after = [&](const std::string& prefix) {
            return item.compare(0, prefix.size(), prefix) == 0 ? positive(item.substr(prefix.size())) : 0;
        };
        if (item == "import") f.import = true;
        else if (const auto bytes = after("shmmax=")) f.shmmax = size_t(bytes);
        else if (const auto bytes = after("requestmax=")) f.requestmax = size_t(bytes);
        else if (const auto n = after("put@"); n && n < 1000000) f.put = int(n);
        else if (const auto n = after("coreput@"); n && n < 1000000) f.coreput = int(n);
        else if (const auto n = after("present@"); n && n < 1000000) f.present = int(n);
        else if (const auto n = after("submit@"); n && n < 1000000) f.submit = int(n);
        else
            throw tp3cli::UsageError("TP3_FAULT: unknown item '" + item +
                                     "' (expected shmmax=BYTES, requestmax=BYTES, import, put@N, coreput@N, present@N or submit@N)");
    }
    return f;
}

Faults faultsFromEnvironment() {
    const char* v = std::getenv("TP3_FAULT");
    return v ? parseFaults(v) : Faults{};
}

}  // namespace tp3w
