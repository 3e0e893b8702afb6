#pragma once

namespace failurespot {

class WorkbenchWindow;

// The annotation panel's wiring: the shown trajectory and its label (from the open project's
// AnnotationController), the taxonomy, the failure-mode editor, and where the annotation
// controller's errors and messages go. Called once by the window after its panels exist.
void bindAnnotationPanel(WorkbenchWindow &window);

} // namespace failurespot
