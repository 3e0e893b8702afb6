#pragma once

namespace failurespot {

class WorkbenchWindow;

// The features view's wiring: when it is shown (by default only for a file without video),
// which dataset's components it draws, and its time axis, cursor and navigation, which are
// the score chart's. Called once by the window after its panels exist.
void bindFeaturesView(WorkbenchWindow &window);

} // namespace failurespot
