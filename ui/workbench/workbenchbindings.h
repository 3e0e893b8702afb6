#pragma once

namespace failurespot {

class WorkbenchWindow;

// Connects every registered workbench action (ui/common/workbenchactions.h) to what it does in
// the window's controller and panels. One table of who-does-what, apart from the layout code.
void bindWorkbenchActions(WorkbenchWindow &window);

} // namespace failurespot
