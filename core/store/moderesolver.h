#pragma once

#include "failuretaxonomy.h"

#include <QString>

#include <map>
#include <vector>

namespace failurespot {

// Reads a mode map (`labels import --mode-map FILE.csv`, docs/labels.md): a CSV file with the
// header "name,mode", one row per foreign name, each mapped onto a mode of `taxonomy` (by id or
// name, matched as FailureTaxonomy::match does). Returns matchKey(name) -> mode id. Throws
// StoreError(Validation or Io) naming the file, the row and the field.
std::map<QString, QString> readModeMap(const QString &file, const FailureTaxonomy &taxonomy);

// Turns the failure-mode text of imported rows into mode ids of a label database: a mapped
// name takes its mapping, a name the taxonomy matches takes that mode, and any other name
// becomes a new mode (id from its name, the name as written) unless `strict`, in which case the
// text is left as it is for validation to refuse. The same foreign name always resolves to the
// same id, so one new mode serves every row that uses it.
class ModeResolver
{
public:
    ModeResolver(FailureTaxonomy taxonomy, std::map<QString, QString> modeMap = {}, bool strict = false);

    // `name`: the display name a file gives next to the id (failure_mode_name), used to match
    // and to name the mode if it is new; empty when the file has none.
    QString resolve(const QString &text, const QString &name = {});
    // The taxonomy with the new modes, for validating the rows.
    const FailureTaxonomy &taxonomy() const { return m_taxonomy; }
    // The modes resolve() added, in the order first met.
    const std::vector<ModeDefinition> &newModes() const { return m_new; }

private:
    QString uniqueId(const QString &name) const;

    FailureTaxonomy m_taxonomy;
    std::map<QString, QString> m_map;
    bool m_strict = false;
    std::vector<ModeDefinition> m_new;
};

} // namespace failurespot
