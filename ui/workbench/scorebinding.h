#pragma once

namespace failurespot {

class WorkbenchWindow;

// The score chart's wiring: the curves, the playhead and seeks, the label's shaded segment, and
// the message when no detector can be trained. Called once by the window after its panels exist.
void bindScorePanel(WorkbenchWindow &window);

} // namespace failurespot
