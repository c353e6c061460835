this is <not xml
