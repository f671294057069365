# edmc-studio (issue 4).
