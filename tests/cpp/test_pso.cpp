// Placeholder: filled by its issue.
#include <gtest/gtest.h>
