// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyMessages.h
 * @brief the text of a VTK error or warning message, without VTK's location header
 *
 * vtkErrorMacro and vtkWarningMacro hand their observers and output windows a text of the form
 * "ERROR: In FILE, line N\nCLASS (0x...): TEXT\n\n". Text() returns TEXT's first line, for a program
 * or a reader that reports VTK's messages as its own one-line messages.
 */
#ifndef vtkRidgeValleyMessages_h
#define vtkRidgeValleyMessages_h

#include <string>

namespace vtkRidgeValleyMessages
{
inline std::string Text(const char* message)
{
  std::string s(message ? message : "");
  const std::size_t colon = s.find("): ");
  if (colon != std::string::npos)
  {
    s = s.substr(colon + 3);
  }
  s = s.substr(0, s.find('\n'));
  while (!s.empty() && s.back() == ' ')
  {
    s.pop_back();
  }
  return s;
}
} // namespace vtkRidgeValleyMessages

#endif
