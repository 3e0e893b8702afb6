#pragma once

#include <QString>

namespace failurespot {

class ActionRegistry;
class FailureTaxonomy;
class WorkbenchSession;
struct RoundModel;

// The sentences the Model tab and the inspection mode show about the current model: the audit
// estimates with their intervals and n (or how many audit labels they still need), the band,
// the stopping hint, the queue's order (auto's shares), the start model and the file's ground
// truth where it has one (rich text); what discovery found per failure mode.
QString estimatesDescription(const WorkbenchSession &session);
QString modeDiscoverySummary(const RoundModel &model, const FailureTaxonomy &taxonomy);

// The current keys of every registered action, by category, as an HTML table (Help > Keyboard
// shortcuts).
QString shortcutsHtml(const ActionRegistry &registry);

} // namespace failurespot
