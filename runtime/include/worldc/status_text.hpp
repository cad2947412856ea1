/**
 * \file worldc/status_text.hpp
 * \brief The message of a failed validation, for the drivers around a
 *   world (the CSV driver, the FMU): "'ELEMENT' FIELD WHAT[ DOMAIN]", e.g.
 *   "'TankerVortices' airspeed is not positive".  It allocates: generated
 *   worlds never call it.
 **********************************************************************/

#ifndef WORLDC_STATUS_TEXT_HPP
#define WORLDC_STATUS_TEXT_HPP

#include <string>

namespace worldc {

class Status;

/// The message of status, which is not ok.
std::string message_of(const Status& status);

}  // namespace worldc

#endif  // WORLDC_STATUS_TEXT_HPP
