#pragma once

#include <QString>

namespace failurespot {

class ActionRegistry;
class FailureTaxonomy;
class WorkbenchSession;
struct WorkbenchModel;

// The sentences the Model tab and the inspection mode show about the current model: who is
// held out and what the AUROCs and the band rest on; what discovery found per failure mode.
QString heldOutDescription(const WorkbenchSession &session);
QString modeDiscoverySummary(const WorkbenchModel &model, const FailureTaxonomy &taxonomy);

// The current keys of every registered action, by category, as an HTML table (Help > Keyboard
// shortcuts).
QString shortcutsHtml(const ActionRegistry &registry);

} // namespace failurespot
