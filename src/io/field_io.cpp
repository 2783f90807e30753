#include "pericontact/field_io.hpp"
