# render: plain-array mesh drawing (issue 4).
