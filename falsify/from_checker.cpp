#include "falsify/from_checker.hpp"

#include <sstream>

#include "core/atomic_file.hpp"
#include "statecharts/charts.hpp"
#include "verify/checks.hpp"

namespace forager::falsify {

std::vector<Lead> search_from_checker(const FalsifyOptions& opt, const std::function<void(const Progress&)>& progress) {
    const auto chart = make_chart(opt.chart, ExitMode::BackoffTurn);
    const verify::Report report = verify::check_chart(*chart);
    std::vector<Lead> leads;
    for (const auto& check : report.checks) {
        if (check.holds()) continue;
        Lead lead{check.name, check.findings.front().summary, verify::property_showing(check.name), "", 0, ""};
        if (!lead.property.empty()) {
            FalsifyOptions one = opt;
            one.properties = lead.property;
            one.out = opt.out + "/" + check.name;
            const FalsifyResult r = run_falsify(one, progress);
            for (const auto& f : r.failures) {
                ++lead.violations;
                const std::string cls = std::string(verify::class_name(f.verdict.cls)) +
                                        (f.verdict.check.empty() ? "" : " (" + f.verdict.check + ")");
                if (lead.classes.find(cls) == std::string::npos) lead.classes += (lead.classes.empty() ? "" : ", ") + cls;
                if (lead.found.empty() && f.verdict.cls == verify::FailureClass::ChartLogic && f.verdict.check == check.name)
                    lead.found = one.out + "/" + f.file + ".toml";
            }
        }
        leads.push_back(lead);
    }
    write_file_atomic(opt.out + "/leads.txt", format_leads(leads));
    return leads;
}

std::string format_leads(const std::vector<Lead>& leads) {
    std::ostringstream o;
    o << "checks the chart fails, and whether a physical scenario shows each:\n";
    for (const auto& l : leads) {
        o << "  " << l.check << ": " << l.summary << "\n    ";
        if (l.property.empty())
            o << "no mission property shows this check: not searched\n";
        else if (!l.found.empty())
            o << "FOUND: " << l.found << " (property " << l.property << ", its replay through the model breaks " << l.check << ")\n";
        else
            o << "not found: property " << l.property << ", " << l.violations << " violation(s)"
              << (l.classes.empty() ? "" : " classed " + l.classes) << ", none breaking " << l.check << " in the model\n";
    }
    return o.str();
}

} // namespace forager::falsify
