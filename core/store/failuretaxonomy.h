#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace failurespot {

// One failure mode of a label database's taxonomy. `id` is what annotations store and exports
// carry ("object-slip"); `name` is what people read ("object slip").
struct ModeDefinition
{
    QString id;
    QString name;
    QString description;
    int order = 0;        // keyboard and display order (F cycles the active modes in it)
    bool retired = false; // still valid for old labels, no longer offered for new ones

    bool operator==(const ModeDefinition &) const = default;
};

// The failure modes a label database accepts (docs/label-store.md "Failure-mode taxonomy").
// A plain value: the store reads it, changes it through TaxonomyStore and hands copies to the
// imports, the CLI and the workbench. Names from other tools are matched loosely, because the
// same mode is spelled "large-amplitude motion", "Large_Amplitude_Motion" or "large amplitude
// motion" depending on who exported it.
class FailureTaxonomy
{
public:
    FailureTaxonomy() = default;
    explicit FailureTaxonomy(std::vector<ModeDefinition> modes); // sorted by order, then id

    // The seed of every new database: failureModeNames() with failureModeTitle() as names.
    static FailureTaxonomy builtIn();
    // Case, spaces, hyphens and underscores removed: the key two spellings must share to match.
    static QString matchKey(const QString &text);
    // The id a new mode named `name` gets: lower case, runs of spaces and underscores as one
    // hyphen ("Object Slip" -> "object-slip"). Empty when the name has no letter or digit.
    static QString idForName(const QString &name);

    const std::vector<ModeDefinition> &modes() const { return m_modes; }
    std::vector<ModeDefinition> activeModes() const;
    QStringList ids() const;
    QStringList activeIds() const;
    bool isEmpty() const { return m_modes.empty(); }

    // Exact id lookup; nullptr when unknown.
    const ModeDefinition *find(const QString &id) const;
    // The mode whose id or name has the same matchKey as `text`; nullptr when none does.
    const ModeDefinition *match(const QString &text) const;
    // The mode's name, or `id` itself for a mode the taxonomy does not know (an old export).
    QString displayName(const QString &id) const;
    // The active mode after `id` in keyboard order, empty after the last (F: none -> first ->
    // ... -> last -> none). A retired or unknown `id` starts again from the first.
    QString nextActive(const QString &id) const;
    int nextOrder() const; // one past the largest order

    // Why `mode` cannot join the taxonomy (empty id or name, an id that is not a slug, an id or
    // name that matches an existing mode), or nullopt when it can.
    std::optional<QString> problemAdding(const ModeDefinition &mode) const;
    // Appends without checking (callers check problemAdding first).
    void append(ModeDefinition mode);
    // Replaces the mode with the same id; false when there is none.
    bool replace(const ModeDefinition &mode);

private:
    std::vector<ModeDefinition> m_modes;
};

} // namespace failurespot
