// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyMessages.h
 * @brief the text of a VTK error or warning message, without VTK's location header
 *
 * vtkErrorMacro and vtkWarningMacro hand their observers and output windows a text of the form
 * "ERROR: In FILE, line N\nCLASS (0x...): TEXT\n\n". Text() returns TEXT's first line, for a program
 * or a reader that reports VTK's messages as its own one-line messages. IsOutOfMemory() tells the
 * error of an algorithm that ran out of memory.
 */
#ifndef vtkRidgeValleyMessages_h
#define vtkRidgeValleyMessages_h

#include <string>

namespace vtkRidgeValleyMessages
{
/// The first words of the error of an algorithm that ran out of memory (vtkRidgeValleyGuard).
constexpr const char* OutOfMemory = "Out of memory";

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

inline bool IsOutOfMemory(const std::string& text)
{
  return text.compare(0, std::char_traits<char>::length(OutOfMemory), OutOfMemory) == 0;
}
} // namespace vtkRidgeValleyMessages

#endif
