<?xml version="1.0"?>
<html><body>a web page, not a robot</body></html>
