#pragma once

namespace failurespot {

class WorkbenchWindow;

// The queue panel's wiring: the controller follows its selection, it follows the controller's
// trajectory, and it shows the round's budget and the taxonomy (the per-mode table's too). Called once by the window after its panels exist.
void bindQueuePanel(WorkbenchWindow &window);

} // namespace failurespot
