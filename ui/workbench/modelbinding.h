#pragma once

namespace failurespot {

class WorkbenchWindow;

// The Model tab's wiring and the status bar's training indicator: training's start, progress
// and end, the notices, the versions and estimates whenever a project opens or a model is
// adopted, and the retrain and cancel buttons. Called once by the window after its panels exist.
void bindModelPanel(WorkbenchWindow &window);

} // namespace failurespot
