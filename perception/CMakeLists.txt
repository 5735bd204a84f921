# perception: being written (senses helper)
